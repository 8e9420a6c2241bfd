// MWMemoryManager.hpp (gc2cl host emulation): the memory manager's init/terminate brackets. Pool
// parameters are accepted and ignored (any count and types); terminate frees nothing on its own,
// since generated code frees each buffer with mwCudaFree first.
#ifndef GC2CL_MW_MEMORY_MANAGER_HPP
#define GC2CL_MW_MEMORY_MANAGER_HPP

#include "MWCudaMemoryFunctions.hpp"
#include "opencl_helper.h"

template <typename... Args>
inline cudaError_t mwMemoryManagerInit(Args&&...) {
  return gc2cl::initialize();
}
template <typename... Args>
inline cudaError_t mwMemoryManagerTerminate(Args&&...) {
  return cudaSuccess;
}

#endif  // GC2CL_MW_MEMORY_MANAGER_HPP
