//
// File: nested.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "opencl_helper.h"
#include "nested.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"nested.cl", nullptr};

/* gc2cl: kernel nested_kernel1 moved to nested.cl */

//
// Arguments    : const real_T x[37]
//                boolean_T b[37]
//                int32_T c[37]
// Return Type  : void
//
void nested(const real_T x[37], boolean_T b[37], int32_T c[37])
{
  real_T (*gpu_x)[37];
  boolean_T (*gpu_b)[37];
  int32_T (*gpu_c)[37];
  cudaMalloc(&gpu_c, 148ULL);
  cudaMalloc(&gpu_b, 37ULL);
  cudaMalloc(&gpu_x, 296ULL);
  cudaMemcpy(*gpu_x, &x[0], 296ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "nested_kernel1", dim3(1U, 1U, 1U), dim3(64U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_b), gc2cl::global_arg(*gpu_c)});
  cudaMemcpy(&b[0], *gpu_b, 37ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(&c[0], *gpu_c, 148ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_b);
  cudaFree(*gpu_c);
}
