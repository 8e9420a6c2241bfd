//
// File: wrapped.cu
//
// GPU Coder version                    : 2.1
// CUDA/C/C++ source code generated on  : 01-Jan-2021 00:00:00
//

// Include Files
#include "wrapped.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void wrapped_kernel1(const real_T x[1000], const real_T
  scale, real_T y[1000]);

static __global__ void wrapped_kernel2(const real_T y[1000], real_T z
  [1000]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[1000]
//                const real_T scale
//                real_T y[1000]
// Return Type  : void
//
static __global__
  __launch_bounds__(1024, 1) void wrapped_kernel1(const real_T x[1000], const
  real_T scale, real_T y[1000])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 1000) {
    y[i] = x[i] * scale;
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T y[1000]
//                real_T z[1000]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void wrapped_kernel2(const real_T
  y[1000], real_T z[1000])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 1000) {
    z[i] = y[i] + 1.0;
  }
}

//
// Arguments    : const real_T x[1000]
//                real_T scale
//                real_T z[1000]
// Return Type  : void
//
void wrapped(const real_T x[1000], real_T scale, real_T z[1000])
{
  real_T (*gpu_x)[1000];
  real_T (*gpu_y)[1000];
  real_T (*gpu_z)[1000];
  cudaMalloc(&gpu_z, 8000ULL);
  cudaMalloc(&gpu_y, 8000ULL);
  cudaMalloc(&gpu_x, 8000ULL);
  cudaMemcpy(*gpu_x, x, 8000ULL, cudaMemcpyHostToDevice);
  // MATLAB 1.x style: the argument list on the line after >>>
  wrapped_kernel1<<<dim3(1U, 1U, 1U), dim3(1024U, 1U, 1U)>>>
    (*gpu_x, scale, *gpu_y);
  // clang-format style, config split between the two dim3
  wrapped_kernel2<<<dim3(1U, 1U, 1U),
    dim3(1024U, 1U, 1U)>>>(
    *gpu_y, *gpu_z);
  cudaMemcpy(z, *gpu_z, 8000ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
  cudaFree(*gpu_z);
}

//
// File trailer for wrapped.cu
//
// [EOF]
//
