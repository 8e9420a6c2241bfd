//
// File: san.cu
//
// A verify test case, not GPU Coder output: the host code reads one element past a stack array
// (an index the input makes 16), undefined behaviour in the export itself. With --sanitize the
// reference stops at it and verify says the finding is the export's own, not the translation's.
//

// Include Files
#include "san.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void san_kernel1(const real_T x[16], real_T y[16]);

// Function Definitions
static __global__ __launch_bounds__(32, 1) void san_kernel1(const real_T x[16],
  real_T y[16])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 16) {
    y[k] = x[k] * 3.0;
  }
}

void san(const real_T x[16], real_T y[16])
{
  real_T (*gpu_x)[16];
  real_T (*gpu_y)[16];
  real_T tbl[16];
  int32_T idx;
  cudaMalloc(&gpu_y, 128ULL);
  cudaMalloc(&gpu_x, 128ULL);
  cudaMemcpy(*gpu_x, &x[0], 128ULL, cudaMemcpyHostToDevice);
  san_kernel1<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(*gpu_x, *gpu_y);
  cudaMemcpy(&y[0], *gpu_y, 128ULL, cudaMemcpyDeviceToHost);
  for (int32_T i{0}; i < 16; i++) {
    tbl[i] = static_cast<real_T>(i);
  }

  idx = static_cast<int32_T>(x[0] >= 0.0) * 16;
  y[0] += tbl[idx];
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
