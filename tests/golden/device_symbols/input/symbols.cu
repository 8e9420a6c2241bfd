//
// File: symbols.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "symbols_types.h"
#include "MWCudaDimUtility.hpp"

// Variable Definitions
static __device__ int32_T counter;
static __device__ real_T acc[8];
static __device__ stats_T stats;

// Function Declarations
static __device__ real_T scaled(real_T v);
static __global__ void symbols_kernel1(const real_T x[], const int32_T n);

// Function Definitions
//
// Arguments    : real_T v
// Return Type  : real_T
//
static __device__ real_T scaled(real_T v)
{
  return v * stats.scale;
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[]
//                const int32_T n
// Return Type  : void
//
static __global__ __launch_bounds__(128, 1) void symbols_kernel1(const real_T x[],
  const int32_T n)
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < n) {
    atomicAdd(&counter, 1);
    if (x[i] > 0.0) {
      atomicAdd(&stats.hits, 1);
    }

    if (i < 8) {
      acc[i] = scaled(x[i]);
    }

    if (i < 4) {
      stats.peak[i] = static_cast<real32_T>(x[i] * 2.0);
    }
  }
}

//
// Arguments    : const real_T x[]
//                int32_T n
//                real_T scale
//                int32_T *count
//                real_T out[8]
//                stats_T *s
// Return Type  : void
//
void symbols(const real_T x[], int32_T n, real_T scale, int32_T *count, real_T out[8],
             stats_T *s)
{
  real_T *gpu_x;
  stats_T init;
  int32_T zero;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 127U) / 128U;
  zero = 0;
  init.scale = scale;
  init.hits = 0;
  for (int32_T k = 0; k < 4; k++) {
    init.peak[k] = 0.0F;
  }

  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 8ULL);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyHostToDevice);
  cudaMemcpyToSymbol(counter, &zero, 4ULL, 0ULL, cudaMemcpyHostToDevice);
  cudaMemcpyToSymbol(stats, &init, sizeof(stats_T), 0ULL, cudaMemcpyHostToDevice);
  symbols_kernel1<<<dim3(grid, 1U, 1U), dim3(128U, 1U, 1U)>>>(gpu_x, n);
  cudaMemcpyFromSymbol(count, counter, 4ULL, 0ULL, cudaMemcpyDeviceToHost);
  cudaMemcpyFromSymbol(out, acc, 64ULL, 0ULL, cudaMemcpyDeviceToHost);
  cudaMemcpyFromSymbol(s, stats, sizeof(stats_T), 0ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
}
