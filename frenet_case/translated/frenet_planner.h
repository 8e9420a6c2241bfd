//
// File: frenet_planner.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

#ifndef FRENET_PLANNER_H
#define FRENET_PLANNER_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void frenet_planner(real_T s0, real_T v0, real_T a0, real_T d0, real_T
  dd0, real_T ddd0, real_T nD, const real_T knots[13], const real_T coef[96],
  const real_T obstacles[24], real_T R_ROBOT, real_T V_MAX, real_T A_MAX, real_T
  K_MAX, real_T K_J, real_T K_T, real_T K_D, real_T K_LAT, real_T K_LON, real_T
  V_REF, real_T cost_data[], int32_T cost_size[1], boolean_T feasible_data[],
  int32_T feasible_size[1], real_T *winner, real_T *nFeasible, real_T nextState
  [6]);

#endif

//
// File trailer for frenet_planner.h
//
// [EOF]
//
