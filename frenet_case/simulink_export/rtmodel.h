//
// File: rtmodel.h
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
#ifndef rtmodel_h_
#define rtmodel_h_
#include "frenet_model.h"
#define MODEL_CLASSNAME                frenet_model
#define MODEL_STEPNAME                 frenet_model_step
#endif                                 // rtmodel_h_

//
// File trailer for generated code.
//
// [EOF]
//
