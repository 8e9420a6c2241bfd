//
// File: gain.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "gain.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void gain_kernel1(const real32_T x[64], real32_T y[64]);

// Function Definitions
static __global__ __launch_bounds__(64, 1) void gain_kernel1(const real32_T x[64],
  real32_T y[64])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 64) {
    y[k] = 2.0F * x[k];
  }
}

void gain(const emlrtStack *, const real32_T x[64], real32_T y[64])
{
  real32_T (*gpu_x)[64];
  real32_T (*gpu_y)[64];
  cudaMalloc(&gpu_y, 256ULL);
  cudaMalloc(&gpu_x, 256ULL);
  cudaMemcpy(*gpu_x, &x[0], 256ULL, cudaMemcpyHostToDevice);
  gain_kernel1<<<dim3(1U, 1U, 1U), dim3(64U, 1U, 1U)>>>(*gpu_x, *gpu_y);
  cudaMemcpy(&y[0], *gpu_y, 256ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
