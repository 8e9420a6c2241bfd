//
// File: wrapped.cu
//
// GPU Coder version                    : 2.1
// CUDA/C/C++ source code generated on  : 01-Jan-2021 00:00:00
//

// Include Files
#include "opencl_helper.h"
#include "wrapped.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"wrapped.cl", nullptr};

/* gc2cl: kernel wrapped_kernel1 moved to wrapped.cl */

/* gc2cl: kernel wrapped_kernel2 moved to wrapped.cl */

//
// Arguments    : const real_T x[1000]
//                real_T scale
//                real_T z[1000]
// Return Type  : void
//
void wrapped(const real_T x[1000], real_T scale, real_T z[1000])
{
  real_T (*gpu_x)[1000];
  real_T (*gpu_y)[1000];
  real_T (*gpu_z)[1000];
  cudaMalloc(&gpu_z, 8000ULL);
  cudaMalloc(&gpu_y, 8000ULL);
  cudaMalloc(&gpu_x, 8000ULL);
  cudaMemcpy(*gpu_x, x, 8000ULL, cudaMemcpyHostToDevice);
  // MATLAB 1.x style: the argument list on the line after >>>
  gc2cl::launch(gc2cl_program, "wrapped_kernel1", dim3(1U, 1U, 1U), dim3(1024U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::scalar_arg<real_T>(scale), gc2cl::global_arg(*gpu_y)});
  // clang-format style, config split between the two dim3
  gc2cl::launch(gc2cl_program, "wrapped_kernel2", dim3(1U, 1U, 1U), dim3(1024U, 1U, 1U),
      {gc2cl::global_arg(*gpu_y),
      gc2cl::global_arg(*gpu_z)});
  cudaMemcpy(z, *gpu_z, 8000ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
  cudaFree(*gpu_z);
}

//
// File trailer for wrapped.cu
//
// [EOF]
//
