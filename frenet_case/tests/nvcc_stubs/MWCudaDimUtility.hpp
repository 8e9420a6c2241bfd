// Minimal stand-in for MathWorks' MWCudaDimUtility.hpp, used ONLY by nvcc compile checks of the
// Frenet export and of golden inputs (MATLAB's headers are not available here). Behaviour per
// gpucoder_patterns.md §4.
#ifndef FRENET_NVCC_STUB_MWCUDADIMUTILITY_HPP
#define FRENET_NVCC_STUB_MWCUDADIMUTILITY_HPP

#include <cuda_runtime.h>

static __inline__ __device__ int mwGetThreadsPerBlock()
{
  return static_cast<int>(blockDim.x * blockDim.y * blockDim.z);
}

static __inline__ __device__ int mwGetBlocksPerGrid()
{
  return static_cast<int>(gridDim.x * gridDim.y * gridDim.z);
}

static __inline__ __device__ unsigned long long mwGetTotalThreadsLaunched()
{
  return static_cast<unsigned long long>(mwGetThreadsPerBlock()) *
         static_cast<unsigned long long>(mwGetBlocksPerGrid());
}

static __inline__ __device__ unsigned long long mwGetGlobalThreadIndex()
{
  unsigned long long block = blockIdx.x + static_cast<unsigned long long>(gridDim.x) *
                             (blockIdx.y + static_cast<unsigned long long>(gridDim.y) * blockIdx.z);
  unsigned long long thread = threadIdx.x + blockDim.x * (threadIdx.y + blockDim.y * threadIdx.z);
  return block * static_cast<unsigned long long>(mwGetThreadsPerBlock()) + thread;
}

static __inline__ __device__ int mwGetThreadIndexWithinBlock()
{
  return static_cast<int>(threadIdx.x + blockDim.x * (threadIdx.y + blockDim.y * threadIdx.z));
}

static __inline__ __device__ int mwGetBlockIndex()
{
  return static_cast<int>(blockIdx.x + gridDim.x * (blockIdx.y + gridDim.y * blockIdx.z));
}

static __inline__ __device__ int mwGetGlobalThreadIndexInXDimension()
{
  return static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
}

static __inline__ __device__ bool mwIsLastBlock()
{
  return blockIdx.x == gridDim.x - 1 && blockIdx.y == gridDim.y - 1 && blockIdx.z == gridDim.z - 1;
}

#endif
