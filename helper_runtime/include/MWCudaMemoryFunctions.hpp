// MWCudaMemoryFunctions.hpp (gc2cl host emulation): mwCudaMalloc/mwCudaFree, the allocation calls
// GPU Coder emits when its memory-manager option is on. Plain cudaMalloc/cudaFree underneath: the
// gc2cl pointer table already makes allocation cheap enough and keeps error codes identical.
#ifndef GC2CL_MW_CUDA_MEMORY_FUNCTIONS_HPP
#define GC2CL_MW_CUDA_MEMORY_FUNCTIONS_HPP

#include "opencl_helper.h"

inline cudaError_t mwCudaMalloc(void** devPtr, size_t size) { return cudaMalloc(devPtr, size); }
template <typename T>
inline cudaError_t mwCudaMalloc(T** devPtr, size_t size) {
  return cudaMalloc(devPtr, size);
}
inline cudaError_t mwCudaFree(void* devPtr) { return cudaFree(devPtr); }

#endif  // GC2CL_MW_CUDA_MEMORY_FUNCTIONS_HPP
