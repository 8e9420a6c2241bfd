//
// File: clip.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "reduce_codegen.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void clip_kernel1(const real_T x[], const int32_T n, real_T y[]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[]
//                const int32_T n
//                real_T y[]
// Return Type  : void
//
static __global__ __launch_bounds__(256, 1) void clip_kernel1(const real_T x[],
  const int32_T n, real_T y[])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < n) {
    y[i] = coder::gpucoder::internal::clampFunc_device(x[i], -1.0, 2.5);
  }
}

//
// Arguments    : const real_T x[]
//                int32_T n
//                real_T y[]
// Return Type  : void
//
void clip(const real_T x[], int32_T n, real_T y[])
{
  real_T *gpu_x;
  real_T *gpu_y;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 255U) / 256U;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 8ULL);
  cudaMalloc(&gpu_y, static_cast<uint64_T>(n) * 8ULL);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyHostToDevice);
  clip_kernel1<<<dim3(grid, 1U, 1U), dim3(256U, 1U, 1U)>>>(gpu_x, n, gpu_y);
  cudaMemcpy(y, gpu_y, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
}
