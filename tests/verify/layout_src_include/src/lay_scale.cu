//
// File: lay_scale.cu
//

// Include Files
#include "lay_scale.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void lay_scale_kernel1(const real32_T a[32], real32_T s,
  real32_T b[32]);

// Function Definitions
static __global__ __launch_bounds__(32, 1) void lay_scale_kernel1(const real32_T
  a[32], real32_T s, real32_T b[32])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 32) {
    b[k] = a[k] * s + 0.5F;
  }
}

void lay_scale(const real32_T a[32], real32_T s, real32_T b[32])
{
  real32_T (*gpu_a)[32];
  real32_T (*gpu_b)[32];
  cudaMalloc(&gpu_b, 128ULL);
  cudaMalloc(&gpu_a, 128ULL);
  cudaMemcpy(*gpu_a, &a[0], 128ULL, cudaMemcpyHostToDevice);
  lay_scale_kernel1<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(*gpu_a, s, *gpu_b);
  cudaMemcpy(&b[0], *gpu_b, 128ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
}
