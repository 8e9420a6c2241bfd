//
// File: prims.cu
//
// Hand-written CUDA in GPU Coder's style, using the warp primitives directly.
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void prims_kernel1(const real32_T x[], const int32_T y[], const
  real_T z[], const int32_T n, real32_T sum[], int32_T bcast[], int32_T scan[],
  real_T seg[], uint32_T vote[], uint32_T active[]);

// Function Definitions
static __global__ __launch_bounds__(512, 1) void prims_kernel1(const real32_T x[],
  const int32_T y[], const real_T z[], const int32_T n, real32_T sum[], int32_T
  bcast[], int32_T scan[], real_T seg[], uint32_T vote[], uint32_T active[])
{
  int32_T i;
  uint32_T lane;
  real32_T s;
  int32_T v;
  int32_T b;
  real_T d;
  uint32_T m;
  uint32_T a;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  lane = static_cast<uint32_T>(mwGetThreadIndexWithinBlock()) % 32U;
  s = i < n ? x[i] : 0.0F;
  v = i < n ? y[i] : 0;
  d = i < n ? z[i] : 0.0;
  for (int32_T o = 16; o > 0; o >>= 1) {
    s += __shfl_xor_sync(MAX_uint32_T, s, o);
  }

  b = __shfl_sync(MAX_uint32_T, v, 3);
  for (uint32_T k = 1U; k < 32U; k <<= 1U) {
    int32_T t;
    t = __shfl_up_sync(MAX_uint32_T, v, k);
    if (lane >= k) {
      v += t;
    }
  }

  d += __shfl_down_sync(MAX_uint32_T, d, 2U, 8);
  __syncwarp();
  m = static_cast<uint32_T>(__any_sync(MAX_uint32_T, (i < n) && (x[i] > 8.0F))) |
    (static_cast<uint32_T>(__all_sync(MAX_uint32_T, i < n)) << 1U);
  a = __activemask();
  if (i < n) {
    sum[i] = s;
    bcast[i] = b;
    scan[i] = v;
    seg[i] = d;
    vote[i] = m;
    active[i] = a;
  }
}

void prims(const real32_T x[], const int32_T y[], const real_T z[], int32_T n,
           uint32_T block, real32_T sum[], int32_T bcast[], int32_T scan[], real_T seg[],
           uint32_T vote[], uint32_T active[])
{
  real32_T *gpu_x;
  int32_T *gpu_y;
  real_T *gpu_z;
  real32_T *gpu_sum;
  int32_T *gpu_bcast;
  int32_T *gpu_scan;
  real_T *gpu_seg;
  uint32_T *gpu_vote;
  uint32_T *gpu_active;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + block - 1U) / block;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_y, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_z, static_cast<uint64_T>(n) * 8ULL);
  cudaMalloc(&gpu_sum, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_bcast, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_scan, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_seg, static_cast<uint64_T>(n) * 8ULL);
  cudaMalloc(&gpu_vote, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_active, static_cast<uint64_T>(n) * 4ULL);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_y, y, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_z, z, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyHostToDevice);
  prims_kernel1<<<dim3(grid, 1U, 1U), dim3(block, 1U, 1U)>>>(gpu_x, gpu_y, gpu_z, n,
    gpu_sum, gpu_bcast, gpu_scan, gpu_seg, gpu_vote, gpu_active);
  cudaMemcpy(sum, gpu_sum, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(bcast, gpu_bcast, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(scan, gpu_scan, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(seg, gpu_seg, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(vote, gpu_vote, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(active, gpu_active, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
  cudaFree(gpu_z);
  cudaFree(gpu_sum);
  cudaFree(gpu_bcast);
  cudaFree(gpu_scan);
  cudaFree(gpu_seg);
  cudaFree(gpu_vote);
  cudaFree(gpu_active);
}
