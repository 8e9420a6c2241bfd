//
// File: frenet_planner_terminate.cu
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

// Include Files
#include "opencl_helper.h"
#include "frenet_planner_terminate.h"
#include "frenet_planner_data.h"
#include <stdio.h>

// Function Definitions
//
// Arguments    : void
// Return Type  : void
//
void frenet_planner_terminate()
{
  cudaError_t errCode;
  errCode = cudaGetLastError();
  if (errCode != cudaSuccess) {
    fprintf(stderr, "ERR[%d] %s:%s\n", errCode, cudaGetErrorName(errCode),
            cudaGetErrorString(errCode));
    exit(errCode);
  }

  isInitialized_frenet_planner = false;
}

//
// File trailer for frenet_planner_terminate.cu
//
// [EOF]
//
