//
// File: stencil.cu
//
// GPU Coder version                    : 1.5
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"stencil.cl", nullptr};

/* gc2cl: kernel stencil_kernel1 moved to stencil.cl */

//
// Arguments    : const real32_T in[4096]
//                real32_T out[4096]
// Return Type  : void
//
void stencil(const real32_T in[4096], real32_T out[4096])
{
  real32_T (*gpu_in)[4096];
  real32_T (*gpu_out)[4096];
  cudaMalloc(&gpu_out, 16384ULL);
  cudaMalloc(&gpu_in, 16384ULL);
  cudaMemcpy(*gpu_in, &in[0], 16384ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "stencil_kernel1", dim3(16U, 1U, 1U), dim3(256U, 1U, 1U),
      {gc2cl::global_arg(*gpu_in), gc2cl::global_arg(*gpu_out)});
  cudaMemcpy(&out[0], *gpu_out, 16384ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_in);
  cudaFree(*gpu_out);
}
