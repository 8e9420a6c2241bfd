//
// File: tiles.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Variable Definitions
static __constant__ real32_T weights[3] = { 0.25F, 0.5F, 0.25F };

// Function Declarations
static __device__ real32_T dot3(const real32_T a[3], const real32_T w[3]);
static __device__ real32_T smooth_at(const real32_T v[], int32_T k, const real32_T w[3]);
static __device__ void accumulate(real32_T *acc, real32_T v);
static __global__ void tiles_kernel1(const real32_T x[], const int32_T n, real32_T y[]);

// Function Definitions
//
// Arguments    : const real32_T a[3]
//                const real32_T w[3]
// Return Type  : real32_T
//
static __device__ real32_T dot3(const real32_T a[3], const real32_T w[3])
{
  return (a[0] * w[0] + a[1] * w[1]) + a[2] * w[2];
}

//
// Arguments    : const real32_T v[]
//                int32_T k
//                const real32_T w[3]
// Return Type  : real32_T
//
static __device__ real32_T smooth_at(const real32_T v[], int32_T k, const real32_T w[3])
{
  return dot3(&v[k - 1], w);
}

//
// Arguments    : real32_T *acc
//                real32_T v
// Return Type  : void
//
static __device__ void accumulate(real32_T *acc, real32_T v)
{
  *acc += v;
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real32_T x[]
//                const int32_T n
//                real32_T y[]
// Return Type  : void
//
static __global__ __launch_bounds__(64, 1) void tiles_kernel1(const real32_T x[],
  const int32_T n, real32_T y[])
{
  __shared__ real32_T tile[66];
  real32_T own[3];
  real32_T acc;
  int32_T i;
  int32_T t;
  t = static_cast<int32_T>(mwGetThreadIndexWithinBlock());
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  tile[t + 1] = i < n ? x[i] : 0.0F;
  if (t == 0) {
    tile[0] = (i > 0) && (i - 1 < n) ? x[i - 1] : 0.0F;
    tile[65] = i + 64 < n ? x[i + 64] : 0.0F;
  }

  __syncthreads();
  own[0] = tile[t];
  own[1] = tile[t + 1];
  own[2] = tile[t + 2];
  acc = 0.0F;
  accumulate(&acc, smooth_at(tile, t + 1, weights));
  accumulate(&acc, dot3(own, weights));
  if (n >= 3) {
    accumulate(&acc, smooth_at(x, i < n - 1 && i > 0 ? i : 1, weights));
  }

  if (i < n) {
    y[i] = acc;
  }
}

//
// Arguments    : const real32_T x[]
//                int32_T n
//                real32_T y[]
// Return Type  : void
//
void tiles(const real32_T x[], int32_T n, real32_T y[])
{
  real32_T *gpu_x;
  real32_T *gpu_y;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 63U) / 64U;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_y, static_cast<uint64_T>(n) * 4ULL);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyHostToDevice);
  tiles_kernel1<<<dim3(grid, 1U, 1U), dim3(64U, 1U, 1U)>>>(gpu_x, n, gpu_y);
  cudaMemcpy(y, gpu_y, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
}
