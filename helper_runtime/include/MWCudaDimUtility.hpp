// MWCudaDimUtility.hpp (gc2cl host emulation): GPU Coder's header of device-side index helpers.
// After translation the helpers live in device/gc2cl_device.h (OpenCL C); host code still includes
// this name, so it only has to compile. It declares nothing.
#ifndef GC2CL_MW_CUDA_DIM_UTILITY_HPP
#define GC2CL_MW_CUDA_DIM_UTILITY_HPP

#include "opencl_helper.h"

// The qualifier and type macros MathWorks' own header defines; generated code may spell them.
#ifndef MW_GC_DEVICE
#define MW_GC_DEVICE
#endif
#ifndef MW_GC_INLINE
#define MW_GC_INLINE inline
#endif
#ifndef GPUCODER_INT32
#define GPUCODER_INT32 int
#define GPUCODER_UINT32 unsigned int
#define GPUCODER_UINT64 unsigned long long
#define GPUCODER_BOOL bool
#endif

#endif  // GC2CL_MW_CUDA_DIM_UTILITY_HPP
