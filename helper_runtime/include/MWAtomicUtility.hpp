// MWAtomicUtility.hpp (gc2cl host emulation): GPU Coder's device atomics header. Its helpers
// (gpu_uint64_atomicAdd, ...) are device code: gc2cl_device.h provides them in OpenCL C. Host code
// that still includes this name compiles against this empty header.
#ifndef GC2CL_MW_ATOMIC_UTILITY_HPP
#define GC2CL_MW_ATOMIC_UTILITY_HPP

#include "opencl_helper.h"

#endif  // GC2CL_MW_ATOMIC_UTILITY_HPP
