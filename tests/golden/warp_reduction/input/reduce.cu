//
// File: reduce.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "reduce.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
namespace coder
{
  namespace gpucoder
  {
    namespace internal
    {
      static __device__ unsigned int maxFunc_device(unsigned int input1, unsigned
        int input2);
    }
  }
}

static __device__ unsigned int b_threadGroupReduction(unsigned int val, unsigned
  int lane, unsigned int mask);

static __device__ unsigned int b_workGroupReduction(unsigned int val, unsigned
  int mask, unsigned int numActiveWarps);

static __global__ __launch_bounds__(1024, 1) void reduce_int_kernel(const
  int32_T x_data[], const int32_T n, int32_T *total, uint32_T *largest);

static __global__ __launch_bounds__(1024, 1) void reduce_real_kernel(const
  real_T x_data[], const int32_T n, real_T *partial);

static __device__ unsigned int shflDown1(unsigned int in1, unsigned int offset,
  unsigned int mask);

static __device__ int shflDown1(int in1, unsigned int offset, unsigned int mask);

static __inline__ __device__ real_T shflDown2(real_T in1, uint32_T offset,
  uint32_T mask);

static __device__ real_T threadGroupReduction(real_T val, uint32_T lane,
  uint32_T mask);

static __device__ int threadGroupReduction(int val, unsigned int lane, unsigned
  int mask);

static __device__ real_T workGroupReduction(real_T val, uint32_T mask, uint32_T
  numActiveWarps);

static __device__ int workGroupReduction(int val, unsigned int mask, unsigned
  int numActiveWarps);

// Function Definitions
//
// Arguments    : unsigned int input1
//                unsigned int input2
// Return Type  : unsigned int
//
namespace coder
{
  namespace gpucoder
  {
    namespace internal
    {
      static __device__ unsigned int maxFunc_device(unsigned int input1, unsigned
        int input2)
      {
        unsigned int output;
        if (input1 >= input2) {
          output = input1;
        } else {
          output = input2;
        }

        return output;
      }
    }
  }
}

//
// Arguments    : unsigned int val
//                unsigned int lane
//                unsigned int mask
// Return Type  : unsigned int
//
static __device__ unsigned int b_threadGroupReduction(unsigned int val, unsigned
  int lane, unsigned int mask)
{
  unsigned int activeSize;
  unsigned int offset;
  activeSize = __popc(mask);
  offset = (activeSize + 1U) / 2U;
  while (activeSize > 1U) {
    unsigned int other;
    other = shflDown1(val, offset, mask);
    if (lane + offset < activeSize) {
      val = coder::gpucoder::internal::maxFunc_device(val, other);
    }

    activeSize = offset;
    offset = (offset + 1U) / 2U;
  }

  return val;
}

//
// Arguments    : unsigned int val
//                unsigned int mask
//                unsigned int numActiveWarps
// Return Type  : unsigned int
//
static __device__ unsigned int b_workGroupReduction(unsigned int val, unsigned
  int mask, unsigned int numActiveWarps)
{
  __shared__ unsigned int shared[32];
  unsigned int lane;
  unsigned int thBlkId;
  thBlkId = static_cast<unsigned int>(mwGetThreadIndexWithinBlock());
  lane = thBlkId % warpSize;
  thBlkId /= warpSize;
  val = b_threadGroupReduction(val, lane, mask);
  if (lane == 0U) {
    shared[thBlkId] = val;
  }

  __syncthreads();
  mask = __ballot_sync(MAX_uint32_T, lane < numActiveWarps);
  val = shared[lane];
  if (thBlkId == 0U) {
    val = b_threadGroupReduction(val, lane, mask);
  }

  return val;
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const int32_T x_data[]
//                const int32_T n
//                int32_T *total
//                uint32_T *largest
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void reduce_int_kernel(const
  int32_T x_data[], const int32_T n, int32_T *total, uint32_T *largest)
{
  long loopEnd;
  unsigned int blockStride;
  unsigned int idx;
  unsigned int m;
  unsigned int thBlkId;
  unsigned int threadId;
  unsigned int threadStride;
  int tmpRed0;
  unsigned int tmpRed1;
  threadStride = static_cast<unsigned int>(mwGetTotalThreadsLaunched());
  threadId = static_cast<unsigned int>(mwGetGlobalThreadIndex());
  thBlkId = static_cast<unsigned int>(mwGetThreadIndexWithinBlock());
  blockStride = static_cast<unsigned int>(mwGetThreadsPerBlock());
  tmpRed0 = 0;
  tmpRed1 = 0U;
  loopEnd = static_cast<long>(n - 1);
  if (mwIsLastBlock()) {
    m = (static_cast<long>(n - 1) + 1L) % static_cast<long>(blockStride);
    if (m > 0U) {
      blockStride = m;
    }
  }

  blockStride = (unsigned int)(blockStride + (static_cast<long>(warpSize) - 1L))
    / warpSize;
  if (static_cast<long>(threadId) <= loopEnd) {
    tmpRed0 = x_data[threadId];
    tmpRed1 = static_cast<unsigned int>(x_data[threadId]);
  }

  m = __ballot_sync(MAX_uint32_T, static_cast<long>(threadId) <= loopEnd);
  for (idx = threadId + threadStride; idx <= static_cast<unsigned int>(loopEnd);
       idx += threadStride) {
    tmpRed0 += x_data[idx];
    tmpRed1 = coder::gpucoder::internal::maxFunc_device(tmpRed1, static_cast<
      unsigned int>(x_data[idx]));
  }

  tmpRed0 = workGroupReduction(tmpRed0, m, blockStride);
  tmpRed1 = b_workGroupReduction(tmpRed1, m, blockStride);
  if (thBlkId == 0U) {
    atomicAdd(&total[0], tmpRed0);
    atomicMax(&largest[0], tmpRed1);
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x_data[]
//                const int32_T n
//                real_T *partial
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void reduce_real_kernel(const
  real_T x_data[], const int32_T n, real_T *partial)
{
  uint32_T idx;
  real_T tmpRed0;
  uint32_T threadStride;
  uint32_T threadId;
  uint32_T thBlkId;
  uint32_T mask;
  uint32_T numActiveThreads;
  uint32_T numActiveWarps;
  uint32_T blockStride;
  uint32_T m;
  threadStride = static_cast<uint32_T>(mwGetTotalThreadsLaunched());
  threadId = static_cast<uint32_T>(mwGetGlobalThreadIndex());
  thBlkId = static_cast<uint32_T>(mwGetThreadIndexWithinBlock());
  blockStride = static_cast<uint32_T>(mwGetThreadsPerBlock());
  tmpRed0 = 0.0;
  numActiveThreads = blockStride;
  if (mwIsLastBlock()) {
    m = static_cast<uint32_T>(n) % blockStride;
    if (m > 0U) {
      numActiveThreads = m;
    }
  }

  numActiveWarps = ((numActiveThreads + warpSize) - 1U) / warpSize;
  if (threadId < static_cast<uint32_T>(n)) {
    tmpRed0 = x_data[threadId];
  }

  mask = __ballot_sync(MAX_uint32_T, threadId < static_cast<uint32_T>(n));
  for (idx = threadId + threadStride; idx < static_cast<uint32_T>(n); idx +=
       threadStride) {
    tmpRed0 += x_data[idx];
  }

  tmpRed0 = workGroupReduction(tmpRed0, mask, numActiveWarps);
  if (thBlkId == 0U) {
    partial[mwGetBlockIndex()] = tmpRed0;
  }
}

//
// Arguments    : unsigned int in1
//                unsigned int offset
//                unsigned int mask
// Return Type  : unsigned int
//
static __device__ unsigned int shflDown1(unsigned int in1, unsigned int offset,
  unsigned int mask)
{
  int *tmp;
  tmp = (int *)&in1;
  *tmp = __shfl_down_sync(mask, *tmp, offset);
  return *(unsigned int *)tmp;
}

//
// Arguments    : int in1
//                unsigned int offset
//                unsigned int mask
// Return Type  : int
//
static __device__ int shflDown1(int in1, unsigned int offset, unsigned int mask)
{
  in1 = __shfl_down_sync(mask, in1, offset);
  return in1;
}

//
// Arguments    : real_T in1
//                uint32_T offset
//                uint32_T mask
// Return Type  : real_T
//
static __inline__ __device__ real_T shflDown2(real_T in1, uint32_T offset,
  uint32_T mask)
{
  int2 tmp;
  tmp = *(int2 *)&in1;
  tmp.x = __shfl_down_sync(mask, tmp.x, offset);
  tmp.y = __shfl_down_sync(mask, tmp.y, offset);
  return *(real_T *)&tmp;
}

//
// Arguments    : real_T val
//                uint32_T lane
//                uint32_T mask
// Return Type  : real_T
//
static __device__ real_T threadGroupReduction(real_T val, uint32_T lane,
  uint32_T mask)
{
  real_T other;
  uint32_T offset;
  uint32_T activeSize;
  activeSize = __popc(mask);
  offset = (activeSize + 1U) / 2U;
  while (activeSize > 1U) {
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
// Arguments    : int val
//                unsigned int lane
//                unsigned int mask
// Return Type  : int
//
static __device__ int threadGroupReduction(int val, unsigned int lane, unsigned
  int mask)
{
  unsigned int activeSize;
  unsigned int offset;
  activeSize = __popc(mask);
  offset = (activeSize + 1U) / 2U;
  while (activeSize > 1U) {
    int other;
    other = shflDown1(val, offset, mask);
    if (lane + offset < activeSize) {
      val += other;
    }

    activeSize = offset;
    offset = (offset + 1U) / 2U;
  }

  return val;
}

//
// Arguments    : real_T val
//                uint32_T mask
//                uint32_T numActiveWarps
// Return Type  : real_T
//
static __device__ real_T workGroupReduction(real_T val, uint32_T mask, uint32_T
  numActiveWarps)
{
  __shared__ real_T shared[32];
  uint32_T lane;
  uint32_T widx;
  uint32_T thBlkId;
  thBlkId = static_cast<uint32_T>(mwGetThreadIndexWithinBlock());
  lane = thBlkId % warpSize;
  widx = thBlkId / warpSize;
  val = threadGroupReduction(val, lane, mask);
  if (lane == 0U) {
    shared[widx] = val;
  }

  __syncthreads();
  mask = __ballot_sync(MAX_uint32_T, lane < numActiveWarps);
  val = shared[lane];
  if (widx == 0U) {
    val = threadGroupReduction(val, lane, mask);
  }

  return val;
}

//
// Arguments    : int val
//                unsigned int mask
//                unsigned int numActiveWarps
// Return Type  : int
//
static __device__ int workGroupReduction(int val, unsigned int mask, unsigned
  int numActiveWarps)
{
  __shared__ int shared[32];
  unsigned int lane;
  unsigned int thBlkId;
  thBlkId = static_cast<unsigned int>(mwGetThreadIndexWithinBlock());
  lane = thBlkId % warpSize;
  thBlkId /= warpSize;
  val = threadGroupReduction(val, lane, mask);
  if (lane == 0U) {
    shared[thBlkId] = val;
  }

  __syncthreads();
  mask = __ballot_sync(MAX_uint32_T, lane < numActiveWarps);
  val = shared[lane];
  if (thBlkId == 0U) {
    val = threadGroupReduction(val, lane, mask);
  }

  return val;
}

//
// Arguments    : const real_T x_data[]
//                const int32_T x_size[1]
//                const int32_T y_data[]
//                uint32_T block
//                real_T partial[4097]
//                int32_T *total
//                uint32_T *largest
// Return Type  : void
//
void reduce(const real_T x_data[], const int32_T x_size[1], const int32_T y_data[],
            uint32_T block, real_T partial[4097], int32_T *total, uint32_T *largest)
{
  real_T *gpu_x_data;
  real_T *gpu_partial;
  int32_T *gpu_y_data;
  int32_T *gpu_total;
  uint32_T *gpu_largest;
  uint32_T grid;
  grid = (static_cast<uint32_T>(x_size[0]) + block - 1U) / block;
  cudaMalloc(&gpu_x_data, static_cast<uint64_T>(x_size[0]) * sizeof(real_T));
  cudaMalloc(&gpu_y_data, static_cast<uint64_T>(x_size[0]) * sizeof(int32_T));
  cudaMalloc(&gpu_partial, static_cast<uint64_T>(grid) * sizeof(real_T));
  cudaMalloc(&gpu_total, 4ULL);
  cudaMalloc(&gpu_largest, 4ULL);
  cudaMemcpy(gpu_x_data, x_data, static_cast<uint64_T>(x_size[0]) * sizeof(real_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_y_data, y_data, static_cast<uint64_T>(x_size[0]) * sizeof(int32_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_total, total, 4ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_largest, largest, 4ULL, cudaMemcpyHostToDevice);
  reduce_real_kernel<<<dim3(grid, 1U, 1U), dim3(block, 1U, 1U)>>>(gpu_x_data,
    x_size[0], gpu_partial);
  reduce_int_kernel<<<dim3(grid, 1U, 1U), dim3(block, 1U, 1U)>>>(gpu_y_data,
    x_size[0], gpu_total, gpu_largest);
  cudaMemcpy(partial, gpu_partial, static_cast<uint64_T>(grid) * sizeof(real_T),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(total, gpu_total, 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(largest, gpu_largest, 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x_data);
  cudaFree(gpu_y_data);
  cudaFree(gpu_partial);
  cudaFree(gpu_total);
  cudaFree(gpu_largest);
}

//
// File trailer for reduce.cu
//
// [EOF]
//
