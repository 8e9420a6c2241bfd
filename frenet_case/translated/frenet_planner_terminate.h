//
// File: frenet_planner_terminate.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

#ifndef FRENET_PLANNER_TERMINATE_H
#define FRENET_PLANNER_TERMINATE_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void frenet_planner_terminate();

#endif

//
// File trailer for frenet_planner_terminate.h
//
// [EOF]
//
