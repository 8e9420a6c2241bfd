//
// File: chartsum.cu
//
// GPU Coder version                    : 24.2
//
// The reduction helpers as Stateflow emits them for chart 5 of a model: every helper, parameter
// and local spelled with the chart's prefix (c5_), the __shared__ partials inside the helper.
//

// Include Files
#include "chartsum.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __inline__ __device__ real_T c5_shflDown2(real_T c5_in1, uint32_T c5_offset,
  uint32_T c5_mask);
static __device__ real_T c5_threadGroupReduction(real_T c5_val, uint32_T c5_lane,
  uint32_T c5_mask);
static __device__ real_T c5_workGroupReduction(real_T c5_val, uint32_T c5_mask,
  uint32_T c5_numActiveWarps);
static __global__ void c5_eML_blk_kernel_kernel1(const real_T c5_x[3000],
  real_T c5_partial[12]);

// Function Definitions
static __inline__ __device__ real_T c5_shflDown2(real_T c5_in1, uint32_T c5_offset,
  uint32_T c5_mask)
{
  int2 c5_tmp;
  c5_tmp = *(int2 *)&c5_in1;
  c5_tmp.x = __shfl_down_sync(c5_mask, c5_tmp.x, c5_offset);
  c5_tmp.y = __shfl_down_sync(c5_mask, c5_tmp.y, c5_offset);
  return *(real_T *)&c5_tmp;
}

static __device__ real_T c5_threadGroupReduction(real_T c5_val, uint32_T c5_lane,
  uint32_T c5_mask)
{
  real_T c5_other;
  uint32_T c5_activeSize;
  uint32_T c5_offset;
  c5_activeSize = __popc(c5_mask);
  c5_offset = (c5_activeSize + 1U) / 2U;
  while (c5_activeSize > 1U) {
    c5_other = c5_shflDown2(c5_val, c5_offset, c5_mask);
    if (c5_lane + c5_offset < c5_activeSize) {
      c5_val += c5_other;
    }

    c5_activeSize = c5_offset;
    c5_offset = (c5_offset + 1U) / 2U;
  }

  return c5_val;
}

static __device__ real_T c5_workGroupReduction(real_T c5_val, uint32_T c5_mask,
  uint32_T c5_numActiveWarps)
{
  __shared__ real_T c5_shared[32];
  uint32_T c5_lane;
  uint32_T c5_thBlkId;
  uint32_T c5_widx;
  c5_thBlkId = static_cast<uint32_T>(mwGetThreadIndexWithinBlock());
  c5_lane = c5_thBlkId % warpSize;
  c5_widx = c5_thBlkId / warpSize;
  c5_val = c5_threadGroupReduction(c5_val, c5_lane, c5_mask);
  if (c5_lane == 0U) {
    c5_shared[c5_widx] = c5_val;
  }

  __syncthreads();
  c5_mask = __ballot_sync(MAX_uint32_T, c5_lane < c5_numActiveWarps);
  c5_val = c5_shared[c5_lane];
  if (c5_widx == 0U) {
    c5_val = c5_threadGroupReduction(c5_val, c5_lane, c5_mask);
  }

  return c5_val;
}

static __global__ __launch_bounds__(256, 1) void c5_eML_blk_kernel_kernel1(const
  real_T c5_x[3000], real_T c5_partial[12])
{
  real_T c5_tmpRed0;
  uint32_T c5_blockStride;
  uint32_T c5_m;
  uint32_T c5_mask;
  uint32_T c5_numActiveThreads;
  uint32_T c5_numActiveWarps;
  uint32_T c5_thBlkId;
  uint32_T c5_threadId;
  c5_threadId = static_cast<uint32_T>(mwGetGlobalThreadIndex());
  c5_thBlkId = static_cast<uint32_T>(mwGetThreadIndexWithinBlock());
  c5_blockStride = static_cast<uint32_T>(mwGetThreadsPerBlock());
  c5_tmpRed0 = 0.0;
  c5_numActiveThreads = c5_blockStride;
  if (mwIsLastBlock()) {
    c5_m = 3000U % c5_blockStride;
    if (c5_m > 0U) {
      c5_numActiveThreads = c5_m;
    }
  }

  c5_numActiveWarps = ((c5_numActiveThreads + warpSize) - 1U) / warpSize;
  if (c5_threadId < 3000U) {
    c5_tmpRed0 = c5_x[c5_threadId];
  }

  c5_mask = __ballot_sync(MAX_uint32_T, c5_threadId < 3000U);
  c5_tmpRed0 = c5_workGroupReduction(c5_tmpRed0, c5_mask, c5_numActiveWarps);
  if (c5_thBlkId == 0U) {
    c5_partial[mwGetBlockIndex()] = c5_tmpRed0;
  }
}

//
// Arguments    : const real_T x[3000]
//                real_T partial[12]
// Return Type  : void
//
void chartsum(const real_T x[3000], real_T partial[12])
{
  real_T (*gpu_x)[3000];
  real_T (*gpu_partial)[12];
  cudaMalloc(&gpu_partial, 96ULL);
  cudaMalloc(&gpu_x, 24000ULL);
  cudaMemcpy(*gpu_x, x, 24000ULL, cudaMemcpyHostToDevice);
  c5_eML_blk_kernel_kernel1<<<dim3(12U, 1U, 1U), dim3(256U, 1U, 1U)>>>(*gpu_x,
    *gpu_partial);
  cudaMemcpy(partial, *gpu_partial, 96ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_partial);
}
