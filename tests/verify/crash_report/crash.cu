//
// File: crash.cu
//
// A verify test case, not GPU Coder output: the host code dies of a signal after its kernel ran
// (as a stray pointer would). Verify must name the executable, the run and the kernel launched
// last, not only an exit status.
//

// Include Files
#include "crash.h"
#include "MWCudaDimUtility.hpp"
#include <csignal>

// Function Declarations
static __global__ void crash_kernel1(const real_T x[16], real_T y[16]);

// Function Definitions
static __global__ __launch_bounds__(32, 1) void crash_kernel1(const real_T x[16],
  real_T y[16])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 16) {
    y[k] = x[k] + 1.0;
  }
}

void crash(const real_T x[16], real_T y[16])
{
  real_T (*gpu_x)[16];
  real_T (*gpu_y)[16];
  cudaMalloc(&gpu_y, 128ULL);
  cudaMalloc(&gpu_x, 128ULL);
  cudaMemcpy(*gpu_x, &x[0], 128ULL, cudaMemcpyHostToDevice);
  crash_kernel1<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(*gpu_x, *gpu_y);
  cudaMemcpy(&y[0], *gpu_y, 128ULL, cudaMemcpyDeviceToHost);
  std::raise(SIGSEGV);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
