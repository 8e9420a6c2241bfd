//
// File: cov.cu
//
// A verify test case, not GPU Coder output: the second kernel writes only a scratch buffer that
// is never copied back, and only the reference launches it (GC2CL_CUDA_REFERENCE_H is defined by
// the reference's cuda_reference.h alone). Every output agrees; verify must still fail the run,
// because the two sides did not run the same kernels.
//

// Include Files
#include "cov.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void cov_kernel1(const real_T x[32], real_T y[32]);
static __global__ void cov_kernel2(real_T scratch[32]);

// Function Definitions
static __global__ __launch_bounds__(32, 1) void cov_kernel1(const real_T x[32],
  real_T y[32])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 32) {
    y[k] = 2.0 * x[k];
  }
}

static __global__ __launch_bounds__(32, 1) void cov_kernel2(real_T scratch[32])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 32) {
    scratch[k] = 1.0;
  }
}

void cov(const real_T x[32], real_T y[32])
{
  real_T (*gpu_x)[32];
  real_T (*gpu_y)[32];
  real_T (*gpu_scratch)[32];
  cudaMalloc(&gpu_scratch, 256ULL);
  cudaMalloc(&gpu_y, 256ULL);
  cudaMalloc(&gpu_x, 256ULL);
  cudaMemcpy(*gpu_x, &x[0], 256ULL, cudaMemcpyHostToDevice);
  cov_kernel1<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(*gpu_x, *gpu_y);
#ifdef GC2CL_CUDA_REFERENCE_H
  cov_kernel2<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(*gpu_scratch);
#endif
  cudaMemcpy(&y[0], *gpu_y, 256ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
  cudaFree(*gpu_scratch);
}
