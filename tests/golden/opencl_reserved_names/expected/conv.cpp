//
// File: conv.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"conv.cl", nullptr};

/* gc2cl: kernel conv_kernel1 moved to conv.cl */

/* gc2cl: kernel conv_kernel2 moved to conv.cl */

//
// Arguments    : const real32_T img[4096]
//                const real32_T kernel[9]
//                real32_T constant
//                real32_T out[4096]
// Return Type  : void
//
void conv(const real32_T img[4096], const real32_T kernel[9], real32_T constant,
          real32_T out[4096])
{
  real32_T (*gpu_img)[4096];
  real32_T (*gpu_kernel)[9];
  real32_T (*gpu_local)[4096];
  real32_T (*gpu_out)[4096];
  cudaMalloc(&gpu_out, 16384ULL);
  cudaMalloc(&gpu_local, 16384ULL);
  cudaMalloc(&gpu_kernel, 36ULL);
  cudaMalloc(&gpu_img, 16384ULL);
  cudaMemcpy(*gpu_img, &img[0], 16384ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_kernel, &kernel[0], 36ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "conv_kernel1", dim3(4U, 1U, 1U), dim3(1024U, 1U, 1U),
      {gc2cl::global_arg(*gpu_img), gc2cl::global_arg(*gpu_kernel), gc2cl::scalar_arg<int32_T>(4),
      gc2cl::global_arg(*gpu_local)});
  gc2cl::launch(gc2cl_program, "conv_kernel2", dim3(4U, 1U, 1U), dim3(1024U, 1U, 1U),
      {gc2cl::global_arg(*gpu_local), gc2cl::scalar_arg<real32_T>(constant),
      gc2cl::global_arg(*gpu_out)});
  cudaMemcpy(&out[0], *gpu_out, 16384ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_img);
  cudaFree(*gpu_kernel);
  cudaFree(*gpu_local);
  cudaFree(*gpu_out);
}
