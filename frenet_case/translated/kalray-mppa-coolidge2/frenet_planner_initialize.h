//
// File: frenet_planner_initialize.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

#ifndef FRENET_PLANNER_INITIALIZE_H
#define FRENET_PLANNER_INITIALIZE_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void frenet_planner_initialize();

#endif

//
// File trailer for frenet_planner_initialize.h
//
// [EOF]
//
