//
// File: reduce.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __device__ real32_T shflDown2(real32_T in1, uint32_T offset, uint32_T mask);

static __device__ real32_T threadGroupReduction(real32_T val, uint32_T lane,
  uint32_T mask);

static __global__ void coder_reduce0(const real32_T x[4096], real32_T out[1]);

static __global__ void reduce_kernel1(real32_T out[1]);

// Function Definitions
//
// Arguments    : real32_T in1
//                uint32_T offset
//                uint32_T mask
// Return Type  : real32_T
//
static __device__ real32_T shflDown2(real32_T in1, uint32_T offset, uint32_T mask)
{
  return __shfl_down_sync(mask, in1, offset);
}

//
// Arguments    : real32_T val
//                uint32_T lane
//                uint32_T mask
// Return Type  : real32_T
//
static __device__ real32_T threadGroupReduction(real32_T val, uint32_T lane,
  uint32_T mask)
{
  uint32_T activeSize;
  uint32_T offset;
  activeSize = __popc(mask);
  offset = (activeSize + 1U) / 2U;
  while (activeSize > 1U) {
    real32_T other;
    other = shflDown2(val, offset, mask);
    if (lane + offset < activeSize) {
      val += other;
    }

    activeSize = offset;
    offset = (offset + 1U) / 2U;
  }

  return val;
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real32_T x[4096]
//                real32_T out[1]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void coder_reduce0(const real32_T
  x[4096], real32_T out[1])
{
  uint32_T mask;
  uint32_T threadId;
  real32_T tmpRed0;
  threadId = static_cast<uint32_T>(mwGetGlobalThreadIndex());
  mask = __ballot_sync(MAX_uint32_T, threadId < 4096U);
  tmpRed0 = 0.0F;
  if (threadId < 4096U) {
    tmpRed0 = x[threadId];
  }

  tmpRed0 = threadGroupReduction(tmpRed0, threadId % warpSize, mask);
  if (threadId % warpSize == 0U) {
    out[0] += tmpRed0;
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                real32_T out[1]
// Return Type  : void
//
static __global__ __launch_bounds__(32, 1) void reduce_kernel1(real32_T out[1])
{
  if (static_cast<int32_T>(mwGetGlobalThreadIndex()) < 1) {
    out[0] = 0.0F;
  }
}

//
// Arguments    : const real32_T x[4096]
// Return Type  : real32_T
//
real32_T reduce(const real32_T x[4096])
{
  real32_T (*gpu_x)[4096];
  real32_T (*gpu_out)[1];
  real32_T out;
  cudaMalloc(&gpu_out, 4ULL);
  cudaMalloc(&gpu_x, 16384ULL);
  cudaMemcpy(*gpu_x, &x[0], 16384ULL, cudaMemcpyHostToDevice);
  reduce_kernel1<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(*gpu_out);
  coder_reduce0<<<dim3(4U, 1U, 1U), dim3(1024U, 1U, 1U)>>>(*gpu_x, *gpu_out);
  cudaMemcpy(&out, *gpu_out, 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_out);
  return out;
}
