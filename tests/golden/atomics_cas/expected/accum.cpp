//
// File: accum.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"accum.cl", nullptr};

/* gc2cl: atomicOpreal_T moved to accum.cl */

/* gc2cl: kernel accum_kernel1 moved to accum.cl */

//
// Arguments    : const real_T x[10000]
//                real_T *total
//                int32_T *count
//                real32_T *fsum
// Return Type  : void
//
void accum(const real_T x[10000], real_T *total, int32_T *count, real32_T *fsum)
{
  real_T (*gpu_x)[10000];
  real_T (*gpu_total)[1];
  int32_T (*gpu_count)[1];
  real32_T (*gpu_fsum)[1];
  cudaMalloc(&gpu_fsum, 4ULL);
  cudaMalloc(&gpu_count, 4ULL);
  cudaMalloc(&gpu_total, 8ULL);
  cudaMalloc(&gpu_x, 80000ULL);
  *total = 0.0;
  *count = 0;
  *fsum = 0.0F;
  cudaMemcpy(*gpu_x, &x[0], 80000ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_total, total, 8ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_count, count, 4ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_fsum, fsum, 4ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "accum_kernel1", dim3(20U, 1U, 1U), dim3(512U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_total), gc2cl::global_arg(*gpu_count),
      gc2cl::global_arg(*gpu_fsum)});
  cudaMemcpy(total, *gpu_total, 8ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(count, *gpu_count, 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(fsum, *gpu_fsum, 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_total);
  cudaFree(*gpu_count);
  cudaFree(*gpu_fsum);
}
