//
// File: gain.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Variable Definitions
static __constant__ real_T gain_table[64];
static __constant__ int32_T offsets[2];

// Function Declarations
static __device__ real_T interp_gain(real_T x);
static __device__ real_T shaped(real_T x, real_T scale);
static __global__ void gain_kernel1(const real_T x[], const int32_T n, real_T y[]);
static __global__ void gain_kernel2(const int32_T n, real_T y[]);

// Function Definitions
//
// Arguments    : real_T x
// Return Type  : real_T
//
static __device__ real_T interp_gain(real_T x)
{
  real_T t;
  int32_T k;
  t = fmin(fmax(x, 0.0), 62.999) ;
  k = static_cast<int32_T>(floor(t));
  return gain_table[k] + (t - static_cast<real_T>(k)) * (gain_table[k + 1] -
    gain_table[k]);
}

//
// Arguments    : real_T x
//                real_T scale
// Return Type  : real_T
//
static __device__ real_T shaped(real_T x, real_T scale)
{
  return scale * interp_gain(x + static_cast<real_T>(offsets[0]));
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[]
//                const int32_T n
//                real_T y[]
// Return Type  : void
//
static __global__ __launch_bounds__(256, 1) void gain_kernel1(const real_T x[],
  const int32_T n, real_T y[])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < n) {
    y[i] = shaped(x[i], 2.0);
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const int32_T n
//                real_T y[]
// Return Type  : void
//
static __global__ __launch_bounds__(256, 1) void gain_kernel2(const int32_T n,
  real_T y[])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < n) {
    y[i] += interp_gain(static_cast<real_T>(offsets[1])) + gain_table[0];
  }
}

//
// Arguments    : const real_T table[64]
//                const int32_T shift[2]
//                const real_T x[]
//                int32_T n
//                real_T y[]
// Return Type  : void
//
void gain(const real_T table[64], const int32_T shift[2], const real_T x[], int32_T n,
          real_T y[])
{
  real_T *gpu_x;
  real_T *gpu_y;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 255U) / 256U;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 8ULL);
  cudaMalloc(&gpu_y, static_cast<uint64_T>(n) * 8ULL);
  cudaMemcpyToSymbol(gain_table, table, 512ULL, 0ULL, cudaMemcpyHostToDevice);
  cudaMemcpyToSymbol(offsets, shift, 8ULL, 0ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyHostToDevice);
  gain_kernel1<<<dim3(grid, 1U, 1U), dim3(256U, 1U, 1U)>>>(gpu_x, n, gpu_y);
  gain_kernel2<<<dim3(grid, 1U, 1U), dim3(256U, 1U, 1U)>>>(n, gpu_y);
  cudaMemcpy(y, gpu_y, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
}
