//
// File: gpu_io.cu
//
// GPU Coder version                    : 2.3
//
// Built for gpuArray inputs and outputs: x and y are device pointers, handed to the kernel as
// they are.

// Include Files
#include "gpu_io.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void gpu_io_kernel1(const real_T x[256], real_T y[256]);

// Function Definitions
static __global__ __launch_bounds__(256, 1) void gpu_io_kernel1(const real_T x[256],
  real_T y[256])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 256) {
    y[i] = x[i] * x[i] - y[i];
  }
}

void gpu_io(const real_T x[256], real_T y[256])
{
  gpu_io_kernel1<<<dim3(1U, 1U, 1U), dim3(256U, 1U, 1U)>>>(x, y);
}
