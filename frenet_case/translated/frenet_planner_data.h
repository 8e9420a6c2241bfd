//
// File: frenet_planner_data.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

#ifndef FRENET_PLANNER_DATA_H
#define FRENET_PLANNER_DATA_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Variable Declarations
extern boolean_T isInitialized_frenet_planner;

#endif

//
// File trailer for frenet_planner_data.h
//
// [EOF]
//
