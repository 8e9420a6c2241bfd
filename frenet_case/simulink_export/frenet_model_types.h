//
// File: frenet_model_types.h
//
// Code generated for Simulink model 'frenet_model'.
//
// Model version                  : 1.4
// Simulink Coder version         : 25.2 (R2025b) 28-Jul-2025
// C/C++ source code generated on : Fri Dec 25 10:00:00 2026
//
// Target selection: ert.tlc
// Embedded hardware selection: ARM Compatible->ARM 64-bit (LP64)
// Code generation objectives: Unspecified
// Validation result: Not run
//
#ifndef frenet_model_types_h_
#define frenet_model_types_h_
#include "rtwtypes.h"
#ifndef struct_emxArray_real_T_frenet_model_T
#define struct_emxArray_real_T_frenet_model_T

struct emxArray_real_T_frenet_model_T
{
  real_T *data;
  int32_T *size;
  int32_T allocatedSize;
  int32_T numDimensions;
  boolean_T canFreeData;
};

#endif                                // struct_emxArray_real_T_frenet_model_T

#ifndef struct_emxArray_boolean_T_frenet_mod_T
#define struct_emxArray_boolean_T_frenet_mod_T

struct emxArray_boolean_T_frenet_mod_T
{
  boolean_T *data;
  int32_T *size;
  int32_T allocatedSize;
  int32_T numDimensions;
  boolean_T canFreeData;
};

#endif                                // struct_emxArray_boolean_T_frenet_mod_T

// Forward declaration for rtModel
typedef struct tag_RTM_frenet_model_T RT_MODEL_frenet_model_T;

#endif                                 // frenet_model_types_h_

//
// File trailer for generated code.
//
// [EOF]
//
