//
// File: atomics.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "atomics.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void atomics_kernel1(const int32_T x[], const int32_T n,
  uint32_T hist[16], uint32_T counters[2], unsigned long long int wide[3], long
  long int swide[1], real32_T f[], real32_T fold[]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const int32_T x[]
//                const int32_T n
//                uint32_T hist[16]
//                uint32_T counters[2]
//                unsigned long long int wide[3]
//                long long int swide[1]
//                real32_T f[]
//                real32_T fold[]
// Return Type  : void
//
static __global__ __launch_bounds__(96, 1) void atomics_kernel1(const int32_T x[],
  const int32_T n, uint32_T hist[16], uint32_T counters[2], unsigned long long
  int wide[3], long long int swide[1], real32_T f[], real32_T fold[])
{
  __shared__ uint32_T tile[16];
  __shared__ uint32_T seen;
  uint32_T thBlkId;
  int32_T i;
  thBlkId = static_cast<uint32_T>(mwGetThreadIndexWithinBlock());
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (thBlkId < 16U) {
    tile[thBlkId] = 0U;
  }

  if (thBlkId == 0U) {
    seen = 0U;
  }

  __syncthreads();
  if (i < n) {
    atomicAdd(&tile[static_cast<uint32_T>(x[i]) & 15U], 1U);
    atomicOr(&seen, 1U << (static_cast<uint32_T>(x[i]) & 31U));
    atomicInc(&counters[0], 6U);
    atomicDec(&counters[1], 9U);
    atomicMax(&wide[0], static_cast<unsigned long long int>(x[i] & 65535) <<
              32ULL);
    atomicAdd(&wide[1], static_cast<unsigned long long int>(x[i] & 255) << 33ULL);
    atomicXor(&wide[2], 1ULL << static_cast<uint32_T>(x[i] & 63));
    atomicMin(&swide[0], static_cast<long long int>(x[i]) * -4294967296LL);
    fold[i] = atomicExch(&f[i], static_cast<real32_T>(x[i]) * 0.5F);
  }

  __syncthreads();
  if (thBlkId < 16U) {
    atomicAdd(&hist[thBlkId], tile[thBlkId]);
  }

  if (thBlkId == 0U) {
    atomicAnd(&counters[1], ~(seen & 0U));
  }
}

//
// Arguments    : const int32_T x[]
//                int32_T n
//                uint32_T hist[16]
//                uint32_T counters[2]
//                unsigned long long int wide[3]
//                long long int swide[1]
//                real32_T f[]
//                real32_T fold[]
// Return Type  : void
//
void atomics(const int32_T x[], int32_T n, uint32_T hist[16], uint32_T counters[2],
             unsigned long long int wide[3], long long int swide[1], real32_T f[],
             real32_T fold[])
{
  int32_T *gpu_x;
  uint32_T *gpu_hist;
  uint32_T *gpu_counters;
  unsigned long long int *gpu_wide;
  long long int *gpu_swide;
  real32_T *gpu_f;
  real32_T *gpu_fold;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 95U) / 96U;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * sizeof(int32_T));
  cudaMalloc(&gpu_hist, 64ULL);
  cudaMalloc(&gpu_counters, 8ULL);
  cudaMalloc(&gpu_wide, 24ULL);
  cudaMalloc(&gpu_swide, 8ULL);
  cudaMalloc(&gpu_f, static_cast<uint64_T>(n) * sizeof(real32_T));
  cudaMalloc(&gpu_fold, static_cast<uint64_T>(n) * sizeof(real32_T));
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * sizeof(int32_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_hist, hist, 64ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_counters, counters, 8ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_wide, wide, 24ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_swide, swide, 8ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_f, f, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyHostToDevice);
  atomics_kernel1<<<dim3(grid, 1U, 1U), dim3(96U, 1U, 1U)>>>(gpu_x, n, gpu_hist,
    gpu_counters, gpu_wide, gpu_swide, gpu_f, gpu_fold);
  cudaMemcpy(hist, gpu_hist, 64ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(counters, gpu_counters, 8ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(wide, gpu_wide, 24ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(swide, gpu_swide, 8ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(f, gpu_f, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(fold, gpu_fold, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_hist);
  cudaFree(gpu_counters);
  cudaFree(gpu_wide);
  cudaFree(gpu_swide);
  cudaFree(gpu_f);
  cudaFree(gpu_fold);
}

//
// File trailer for atomics.cu
//
// [EOF]
//
