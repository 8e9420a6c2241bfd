//
// File: mixed.cu
//
// GPU Coder version                    : 24.1
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"mixed.cl", nullptr};
struct mixed_kernel1_args {
  double gain;
  std::uint64_t seed;
  std::int32_t n;
  float lo;
  std::int16_t shift;
  std::uint8_t clampOn;
  std::uint8_t gc2cl_pad0[5];
};
static_assert(sizeof(mixed_kernel1_args) == 32, "mixed_kernel1_args must match its OpenCL twin");

/* gc2cl: kernel mixed_kernel1 moved to mixed.cl */

//
// Arguments    : const real_T x[512]
//                real_T y[512]
// Return Type  : void
//
void mixed(const real_T x[512], real_T y[512])
{
  real_T (*gpu_x)[512];
  real_T (*gpu_y)[512];
  cudaMalloc(&gpu_y, 4096ULL);
  cudaMalloc(&gpu_x, 4096ULL);
  cudaMemcpy(*gpu_x, &x[0], 4096ULL, cudaMemcpyHostToDevice);
  { mixed_kernel1_args gc2cl_args_v{}; gc2cl_args_v.gain = static_cast<real_T>(2.5);
      gc2cl_args_v.clampOn = static_cast<boolean_T>(true);
      gc2cl_args_v.n = static_cast<int32_T>(512); gc2cl_args_v.lo = static_cast<real32_T>(-1.0F);
      gc2cl_args_v.shift = static_cast<int16_T>(static_cast<int16_T>(3));
      gc2cl_args_v.seed = static_cast<uint64_T>(42ULL);
      gc2cl::launch(gc2cl_program, "mixed_kernel1", dim3(1U, 1U, 1U), dim3(512U, 1U, 1U),
      {gc2cl::packed_arg(&gc2cl_args_v, sizeof gc2cl_args_v), gc2cl::global_arg(*gpu_x),
      gc2cl::global_arg(*gpu_y)}); }
  cudaMemcpy(&y[0], *gpu_y, 4096ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
