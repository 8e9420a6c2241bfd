// Minimal stand-in for MathWorks' MWCudaDimUtility.hpp, used ONLY by the nvcc compile test of the
// Frenet export (MATLAB's headers are not available here). Behaviour per gpucoder_patterns.md §4.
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

#endif
