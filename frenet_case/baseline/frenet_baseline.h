//
// File: frenet_baseline.h
//
// Embedded Coder version               : 24.1
// C/C++ source code generated on       : 13-Dec-2026 09:14:02
//
// The study's sequential baseline: the same MATLAB function (../model/frenet_planner.m) built
// with Embedded Coder for the CPU, with the early exits a sequential loop allows.
//

#ifndef FRENET_BASELINE_H
#define FRENET_BASELINE_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
// Same arguments as the GPU export's frenet_planner(). cost_data[c] is +Inf where candidate c is
// infeasible (the loop stops at the first failed check).
extern void frenet_baseline(real_T s0, real_T v0, real_T a0, real_T d0, real_T
  dd0, real_T ddd0, real_T nD, const real_T knots[13], const real_T coef[96],
  const real_T obstacles[24], real_T R_ROBOT, real_T V_MAX, real_T A_MAX, real_T
  K_MAX, real_T K_J, real_T K_T, real_T K_D, real_T K_LAT, real_T K_LON, real_T
  V_REF, real_T cost_data[], int32_T cost_size[1], boolean_T feasible_data[],
  int32_T feasible_size[1], real_T *winner, real_T *nFeasible, real_T nextState
  [6]);

#endif

//
// File trailer for frenet_baseline.h
//
// [EOF]
//
