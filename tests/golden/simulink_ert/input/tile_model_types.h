//
// File: tile_model_types.h
//
// Code generated for Simulink model 'tile_model'.
//
// Target selection: ert.tlc
//
#ifndef tile_model_types_h_
#define tile_model_types_h_
#include "rtwtypes.h"
#ifndef struct_emxArray_real32_T_tile_model_T
#define struct_emxArray_real32_T_tile_model_T

struct emxArray_real32_T_tile_model_T
{
  real32_T *data;
  int32_T *size;
  int32_T allocatedSize;
  int32_T numDimensions;
  boolean_T canFreeData;
};

#endif                                // struct_emxArray_real32_T_tile_model_T

// Simulink truncates long type names: the suffix is cut, not the element type.
#ifndef struct_emxArray_int32_T_tile_mod_T
#define struct_emxArray_int32_T_tile_mod_T

struct emxArray_int32_T_tile_mod_T
{
  int32_T *data;
  int32_T *size;
  int32_T allocatedSize;
  int32_T numDimensions;
  boolean_T canFreeData;
};

#endif                                // struct_emxArray_int32_T_tile_mod_T
#endif                                 // tile_model_types_h_
