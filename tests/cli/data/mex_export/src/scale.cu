//
// File: scale.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "scale.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void scale_kernel1(const int32_T x[64], int32_T y[64]);

// Function Definitions
static __global__ __launch_bounds__(64, 1) void scale_kernel1(const int32_T x[64],
  int32_T y[64])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 64) {
    y[k] = x[k] < MAX_int32_T / 3 ? 3 * x[k] : MAX_int32_T;
  }
}

void scale(const int32_T x[64], int32_T y[64])
{
  int32_T (*gpu_x)[64];
  int32_T (*gpu_y)[64];
  cudaMalloc(&gpu_y, 256ULL);
  cudaMalloc(&gpu_x, 256ULL);
  cudaMemcpy(*gpu_x, &x[0], 256ULL, cudaMemcpyHostToDevice);
  scale_kernel1<<<dim3(1U, 1U, 1U), dim3(64U, 1U, 1U)>>>(*gpu_x, *gpu_y);
  cudaMemcpy(&y[0], *gpu_y, 256ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
