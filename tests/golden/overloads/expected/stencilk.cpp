//
// File: stencilk.cu
//
// GPU Coder version                    : 1.3
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"stencilk.cl", nullptr};

/* gc2cl: minFunc_device moved to stencilk.cl */

/* gc2cl: minFunc_device moved to stencilk.cl */

/* gc2cl: kernel stencilKernel moved to stencilk.cl */

/* gc2cl: kernel stencilKernel_1 moved to stencilk.cl */

//
// Arguments    : const real32_T a[8160]
//                const int32_T b[8160]
//                real32_T c[8160]
//                int32_T d[8160]
// Return Type  : void
//
void stencilk(const real32_T a[8160], const int32_T b[8160], real32_T c[8160],
              int32_T d[8160])
{
  real32_T (*gpu_a)[8160];
  real32_T (*gpu_c)[8160];
  int32_T (*gpu_b)[8160];
  int32_T (*gpu_d)[8160];
  cudaMalloc(&gpu_a, 32640ULL);
  cudaMalloc(&gpu_b, 32640ULL);
  cudaMalloc(&gpu_c, 32640ULL);
  cudaMalloc(&gpu_d, 32640ULL);
  cudaMemcpy(*gpu_a, &a[0], 32640ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_b, &b[0], 32640ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "stencilKernel", 32U, 256U, {gc2cl::global_arg(*gpu_a),
      gc2cl::global_arg(*gpu_c)});
  gc2cl::launch(gc2cl_program, "stencilKernel_1", 32U, 256U, {gc2cl::global_arg(*gpu_b),
      gc2cl::scalar_arg<int32_T>(7), gc2cl::global_arg(*gpu_d)});
  cudaMemcpy(&c[0], *gpu_c, 32640ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(&d[0], *gpu_d, 32640ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
  cudaFree(*gpu_c);
  cudaFree(*gpu_d);
}
