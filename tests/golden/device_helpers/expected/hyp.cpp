//
// File: hyp.cu
//
// GPU Coder version                    : 2.1
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"
#include <cmath>

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"hyp.cl", nullptr};

/* gc2cl: rt_hypotd_snf moved to hyp.cl */

/* gc2cl: kernel hyp_kernel1 moved to hyp.cl */

//
// Arguments    : const real_T a[1000]
//                const real_T b[1000]
//                real_T c[1000]
// Return Type  : void
//
void hyp(const real_T a[1000], const real_T b[1000], real_T c[1000])
{
  real_T (*gpu_a)[1000];
  real_T (*gpu_b)[1000];
  real_T (*gpu_c)[1000];
  cudaMalloc(&gpu_c, 8000ULL);
  cudaMalloc(&gpu_b, 8000ULL);
  cudaMalloc(&gpu_a, 8000ULL);
  cudaMemcpy(*gpu_a, &a[0], 8000ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_b, &b[0], 8000ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "hyp_kernel1", dim3(1U, 1U, 1U), dim3(1024U, 1U, 1U),
      {gc2cl::global_arg(*gpu_a), gc2cl::global_arg(*gpu_b), gc2cl::global_arg(*gpu_c)});
  cudaMemcpy(&c[0], *gpu_c, 8000ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
  cudaFree(*gpu_c);
}
