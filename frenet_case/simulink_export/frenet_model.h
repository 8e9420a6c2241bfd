//
// File: frenet_model.h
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
#ifndef frenet_model_h_
#define frenet_model_h_
#include <cmath>
#include <stdio.h>
#include "rtwtypes.h"
#include "frenet_model_types.h"

extern "C"
{

#include "rt_nonfinite.h"

}

// Macros for accessing real-time model data structure
#ifndef rtmGetErrorStatus
#define rtmGetErrorStatus(rtm)         ((rtm)->errorStatus)
#endif

#ifndef rtmSetErrorStatus
#define rtmSetErrorStatus(rtm, val)    ((rtm)->errorStatus = (val))
#endif

// Block states (default storage) for system '<Root>'
struct DW_frenet_model_T {
  emxArray_real_T_frenet_model_T gpu_cost;// '<Root>/Frenet Planner'
  emxArray_boolean_T_frenet_mod_T gpu_feasible;// '<Root>/Frenet Planner'
  real_T (*gpu_obsR2)[8];              // '<Root>/Frenet Planner'
  real_T (*gpu_coef)[96];              // '<Root>/Frenet Planner'
  real_T (*gpu_obstacles)[24];         // '<Root>/Frenet Planner'
  real_T (*gpu_knots)[13];             // '<Root>/Frenet Planner'
  int32_T gpu_cost_size[1];            // '<Root>/Frenet Planner'
  int32_T gpu_feasible_size[1];        // '<Root>/Frenet Planner'
};

// External inputs (root inport signals with default storage)
struct ExtU_frenet_model_T {
  real_T s0;                           // '<Root>/s0'
  real_T v0;                           // '<Root>/v0'
  real_T a0;                           // '<Root>/a0'
  real_T d0;                           // '<Root>/d0'
  real_T dd0;                          // '<Root>/dd0'
  real_T ddd0;                         // '<Root>/ddd0'
  real_T nD;                           // '<Root>/nD'
  real_T knots[13];                    // '<Root>/knots'
  real_T coef[96];                     // '<Root>/coef'
  real_T obstacles[24];                // '<Root>/obstacles'
  real_T R_ROBOT;                      // '<Root>/R_ROBOT'
  real_T V_MAX;                        // '<Root>/V_MAX'
  real_T A_MAX;                        // '<Root>/A_MAX'
  real_T K_MAX;                        // '<Root>/K_MAX'
  real_T K_J;                          // '<Root>/K_J'
  real_T K_T;                          // '<Root>/K_T'
  real_T K_D;                          // '<Root>/K_D'
  real_T K_LAT;                        // '<Root>/K_LAT'
  real_T K_LON;                        // '<Root>/K_LON'
  real_T V_REF;                        // '<Root>/V_REF'
};

// External outputs (root outports fed by signals with default storage)
struct ExtY_frenet_model_T {
  real_T cost[400000];                 // '<Root>/cost'
  int32_T cost_size;                   // '<Root>/cost'
  boolean_T feasible[400000];          // '<Root>/feasible'
  int32_T feasible_size;               // '<Root>/feasible'
  real_T winner;                       // '<Root>/winner'
  real_T nFeasible;                    // '<Root>/nFeasible'
  real_T nextState[6];                 // '<Root>/nextState'
};

// Real-time Model Data Structure
struct tag_RTM_frenet_model_T {
  const char_T * volatile errorStatus;
};

// Block states (default storage)
extern struct DW_frenet_model_T frenet_model_DW;

// External inputs (root inport signals with default storage)
extern struct ExtU_frenet_model_T frenet_model_U;

// External outputs (root outports fed by signals with default storage)
extern struct ExtY_frenet_model_T frenet_model_Y;

#ifdef __cplusplus

extern "C"
{

#endif

  // Model entry point functions
  extern void frenet_model_initialize(void);
  extern void frenet_model_step(void);
  extern void frenet_model_terminate(void);

#ifdef __cplusplus

}

#endif

// Real-time Model object
#ifdef __cplusplus

extern "C"
{

#endif

  extern RT_MODEL_frenet_model_T *const frenet_model_M;

#ifdef __cplusplus

}

#endif

//-
//  The generated code includes comments that allow you to trace directly
//  back to the appropriate location in the model.  The basic format
//  is <system>/block_name, where system is the system number (uniquely
//  assigned by Simulink) and block_name is the name of the block.
//
//  Here is the system hierarchy for this model
//
//  '<Root>' : 'frenet_model'
//  '<S1>'   : 'frenet_model/Frenet Planner'

#endif                                 // frenet_model_h_

//
// File trailer for generated code.
//
// [EOF]
//
