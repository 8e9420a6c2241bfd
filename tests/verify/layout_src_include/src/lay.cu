//
// File: lay.cu
//

// Include Files
#include "lay.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void lay_kernel1(const real_T x[64], real_T y[64]);

// Function Definitions
static __global__ __launch_bounds__(64, 1) void lay_kernel1(const real_T x[64],
  real_T y[64])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 64) {
    y[k] = x[k] * x[k] - 1.0;
  }
}

void lay(const real_T x[64], real_T y[64])
{
  real_T (*gpu_x)[64];
  real_T (*gpu_y)[64];
  cudaMalloc(&gpu_y, 512ULL);
  cudaMalloc(&gpu_x, 512ULL);
  cudaMemcpy(*gpu_x, &x[0], 512ULL, cudaMemcpyHostToDevice);
  lay_kernel1<<<dim3(1U, 1U, 1U), dim3(64U, 1U, 1U)>>>(*gpu_x, *gpu_y);
  cudaMemcpy(&y[0], *gpu_y, 512ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
