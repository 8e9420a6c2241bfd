// MWCudaDimUtility.hpp (gc2cl host emulation): GPU Coder's header of device-side index helpers.
// After translation the helpers live in device/gc2cl_device.h (OpenCL C); host code still includes
// this name, so it only has to compile. It declares nothing.
#ifndef GC2CL_MW_CUDA_DIM_UTILITY_HPP
#define GC2CL_MW_CUDA_DIM_UTILITY_HPP

#include "opencl_helper.h"

#endif  // GC2CL_MW_CUDA_DIM_UTILITY_HPP
