//
// File: stencilk.cu
//
// GPU Coder version                    : 1.3
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __device__ int32_T minFunc_device(int32_T a, int32_T b);

static __device__ real32_T minFunc_device(real32_T a, real32_T b);

static __global__ void stencilKernel(const real32_T in[8160], real32_T out[8160]);

static __global__ void stencilKernel(const int32_T in[8160], const int32_T lim,
  int32_T out[8160]);

// Function Definitions
//
// Arguments    : int32_T a
//                int32_T b
// Return Type  : int32_T
//
static __device__ int32_T minFunc_device(int32_T a, int32_T b)
{
  return (a < b) ? a : b;
}

//
// Arguments    : real32_T a
//                real32_T b
// Return Type  : real32_T
//
static __device__ real32_T minFunc_device(real32_T a, real32_T b)
{
  return (a < b) ? a : b;
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real32_T in[8160]
//                real32_T out[8160]
// Return Type  : void
//
static __global__ __launch_bounds__(256, 1) void stencilKernel(const real32_T in
  [8160], real32_T out[8160])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 8160) {
    out[i] = minFunc_device(in[i], 1.0F);
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const int32_T in[8160]
//                const int32_T lim
//                int32_T out[8160]
// Return Type  : void
//
static __global__ __launch_bounds__(256, 1) void stencilKernel(const int32_T in
  [8160], const int32_T lim, int32_T out[8160])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 8160) {
    out[i] = minFunc_device(in[i], lim);
  }
}

//
// Arguments    : const real32_T a[8160]
//                const int32_T b[8160]
//                real32_T c[8160]
//                int32_T d[8160]
// Return Type  : void
//
void stencilk(const real32_T a[8160], const int32_T b[8160], real32_T c[8160],
              int32_T d[8160])
{
  real32_T (*gpu_a)[8160];
  real32_T (*gpu_c)[8160];
  int32_T (*gpu_b)[8160];
  int32_T (*gpu_d)[8160];
  cudaMalloc(&gpu_a, 32640ULL);
  cudaMalloc(&gpu_b, 32640ULL);
  cudaMalloc(&gpu_c, 32640ULL);
  cudaMalloc(&gpu_d, 32640ULL);
  cudaMemcpy(*gpu_a, &a[0], 32640ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_b, &b[0], 32640ULL, cudaMemcpyHostToDevice);
  stencilKernel<<<32U, 256U>>>(*gpu_a, *gpu_c);
  stencilKernel<<<32U, 256U>>>(*gpu_b, 7, *gpu_d);
  cudaMemcpy(&c[0], *gpu_c, 32640ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(&d[0], *gpu_d, 32640ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
  cudaFree(*gpu_c);
  cudaFree(*gpu_d);
}
