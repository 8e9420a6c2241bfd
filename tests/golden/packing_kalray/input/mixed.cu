//
// File: mixed.cu
//
// GPU Coder version                    : 24.1
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void mixed_kernel1(const real_T gain, const boolean_T
  clampOn, const int32_T n, const real32_T lo, const int16_T shift, const
  uint64_T seed, const real_T x[512], real_T y[512]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T gain
//                const boolean_T clampOn
//                const int32_T n
//                const real32_T lo
//                const int16_T shift
//                const uint64_T seed
//                const real_T x[512]
//                real_T y[512]
// Return Type  : void
//
static __global__ __launch_bounds__(512, 1) void mixed_kernel1(const real_T gain,
  const boolean_T clampOn, const int32_T n, const real32_T lo, const int16_T
  shift, const uint64_T seed, const real_T x[512], real_T y[512])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < n) {
    real_T v;
    v = x[i] * gain + static_cast<real_T>(shift) + static_cast<real_T>(seed & 1ULL);
    if (clampOn && (v < static_cast<real_T>(lo))) {
      v = static_cast<real_T>(lo);
    }

    y[i] = v;
  }
}

//
// Arguments    : const real_T x[512]
//                real_T y[512]
// Return Type  : void
//
void mixed(const real_T x[512], real_T y[512])
{
  real_T (*gpu_x)[512];
  real_T (*gpu_y)[512];
  cudaMalloc(&gpu_y, 4096ULL);
  cudaMalloc(&gpu_x, 4096ULL);
  cudaMemcpy(*gpu_x, &x[0], 4096ULL, cudaMemcpyHostToDevice);
  mixed_kernel1<<<dim3(1U, 1U, 1U), dim3(512U, 1U, 1U)>>>(2.5, true, 512, -1.0F,
    static_cast<int16_T>(3), 42ULL, *gpu_x, *gpu_y);
  cudaMemcpy(&y[0], *gpu_y, 4096ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
