//
// File: frenet_planner_types.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

#ifndef FRENET_PLANNER_TYPES_H
#define FRENET_PLANNER_TYPES_H

// Include Files
#include "rtwtypes.h"

#endif

//
// File trailer for frenet_planner_types.h
//
// [EOF]
//
