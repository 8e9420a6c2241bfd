//
// File: bi.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"bi.cl", nullptr};

/* gc2cl: kernel bi_kernel1 moved to bi.cl */

//
// Arguments    : const real_T x[1024]
//                int32_T n
//                real_T y[1024]
// Return Type  : void
//
void bi(const real_T x[1024], int32_T n, real_T y[1024])
{
  real_T (*gpu_x)[1024];
  real_T (*gpu_y)[1024];
  cudaMalloc(&gpu_y, 8192ULL);
  cudaMalloc(&gpu_x, 8192ULL);
  cudaMemcpy(*gpu_x, &x[0], 8192ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "bi_kernel1", dim3(1U, 1U, 1U), dim3(1024U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(*gpu_y)});
  cudaMemcpy(&y[0], *gpu_y, 8192ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
