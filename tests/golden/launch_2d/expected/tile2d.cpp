//
// File: tile2d.cu
//
// GPU Coder version                    : 1.0
//

// Include Files
#include "opencl_helper.h"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"tile2d.cl", nullptr};

/* gc2cl: kernel tile2d_kernel1 moved to tile2d.cl */

//
// Arguments    : const real32_T img[307200]
//                real32_T out[307200]
// Return Type  : void
//
void tile2d(const real32_T img[307200], real32_T out[307200])
{
  real32_T (*gpu_img)[307200];
  real32_T (*gpu_out)[307200];
  cudaMalloc(&gpu_out, 1228800ULL);
  cudaMalloc(&gpu_img, 1228800ULL);
  cudaMemcpy((void *)gpu_img, (void *)&img[0], 1228800ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "tile2d_kernel1", dim3(20U, 15U, 1U), dim3(32U, 32U, 1U),
      {gc2cl::global_arg(*gpu_img), gc2cl::global_arg(*gpu_out)});
  cudaMemcpy((void *)&out[0], (void *)gpu_out, 1228800ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_img);
  cudaFree(gpu_out);
}
