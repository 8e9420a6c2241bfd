//
// File: scale.cu
//
// GPU Coder version                    : 24.1
//
// A kernel that builds (scale_kernel1), one that does not (scale_kernel2 calls a function OpenCL
// does not have) and host code with a C++ error (an undeclared identifier): what --check finds.

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void scale_kernel1(const real32_T a[256], real32_T b[256]);

static __global__ void scale_kernel2(real32_T b[256]);

// Function Definitions
static __global__ __launch_bounds__(256, 1) void scale_kernel1(const real32_T a
  [256], real32_T b[256])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 256) {
    b[i] = a[i] * 2.0F;
  }
}

static __global__ __launch_bounds__(256, 1) void scale_kernel2(real32_T b[256])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 256) {
    b[i] = not_an_opencl_function(b[i]);
  }
}

void scale(const real32_T a[256], real32_T b[256])
{
  real32_T (*gpu_a)[256];
  real32_T (*gpu_b)[256];
  cudaMalloc(&gpu_b, 1024ULL);
  cudaMalloc(&gpu_a, 1024ULL);
  cudaMemcpy(*gpu_a, &a[0], 1024ULL, cudaMemcpyHostToDevice);
  scale_kernel1<<<dim3(1U, 1U, 1U), dim3(256U, 1U, 1U)>>>(*gpu_a, *gpu_b);
  scale_kernel2<<<dim3(1U, 1U, 1U), dim3(256U, 1U, 1U)>>>(*gpu_b);
  cudaMemcpy(&b[0], *gpu_b, 1024ULL, cudaMemcpyDeviceToHost);
  undeclared_host_counter++;
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
}
