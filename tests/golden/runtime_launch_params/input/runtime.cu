//
// File: runtime.cu
//
// GPU Coder version                    : 2.0
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void runtime_kernel1(const int32_T n, const int32_T it,
  real_T y[4096]);

static __global__ void runtime_kernel2(real_T y[4096]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const int32_T n
//                const int32_T it
//                real_T y[4096]
// Return Type  : void
//
static __global__ __launch_bounds__(512, 1) void runtime_kernel1(const int32_T n,
  const int32_T it, real_T y[4096])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < n) {
    y[i] += static_cast<real_T>(it);
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                real_T y[4096]
// Return Type  : void
//
static __global__ __launch_bounds__(256, 1) void runtime_kernel2(real_T y[4096])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 4096) {
    y[i] = 0.0;
  }
}

//
// Arguments    : int32_T n
//                real_T y[4096]
// Return Type  : void
//
void runtime(int32_T n, real_T y[4096])
{
  dim3 block;
  dim3 grid;
  real_T (*gpu_y)[4096];
  boolean_T validLaunchParams;
  cudaMalloc(&gpu_y, 32768ULL);
  // bare integers as the launch configuration
  runtime_kernel2<<<16U, 256U>>>(*gpu_y);
  mwGetLaunchParameters(static_cast<real_T>(n), &grid, &block, 65535U);
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(n), &grid,
    &block, 512U, 65535U);
  for (int32_T it = 0; it < 3; it++) {
    if (validLaunchParams) {
      runtime_kernel1<<<grid, block>>>(n, it, *gpu_y);
    } else {
      runtime_kernel2<<<16U, 256U>>>(*gpu_y);
    }
  }

  cudaMemcpy(&y[0], *gpu_y, 32768ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_y);
}
