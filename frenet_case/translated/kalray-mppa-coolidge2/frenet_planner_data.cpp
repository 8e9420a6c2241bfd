//
// File: frenet_planner_data.cu
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

// Include Files
#include "opencl_helper.h"
#include "frenet_planner_data.h"

// Variable Definitions
boolean_T isInitialized_frenet_planner{ false };

//
// File trailer for frenet_planner_data.cu
//
// [EOF]
//
