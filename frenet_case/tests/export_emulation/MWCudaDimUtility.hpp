// CPU-emulation version of MathWorks' MWCudaDimUtility.hpp (behaviour per gpucoder_patterns.md §4).
#pragma once
#include "cuda_emulation.h"

inline int mwGetThreadsPerBlock() { return static_cast<int>(blockDim.x * blockDim.y * blockDim.z); }
inline int mwGetBlocksPerGrid() { return static_cast<int>(gridDim.x * gridDim.y * gridDim.z); }
inline unsigned long long mwGetTotalThreadsLaunched()
{
  return static_cast<unsigned long long>(mwGetThreadsPerBlock()) *
         static_cast<unsigned long long>(mwGetBlocksPerGrid());
}
inline unsigned long long mwGetGlobalThreadIndex()
{
  const unsigned long long block =
      blockIdx.x + static_cast<unsigned long long>(gridDim.x) * (blockIdx.y + gridDim.y * blockIdx.z);
  const unsigned long long thread = threadIdx.x + blockDim.x * (threadIdx.y + blockDim.y * threadIdx.z);
  return block * static_cast<unsigned long long>(mwGetThreadsPerBlock()) + thread;
}
