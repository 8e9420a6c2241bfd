//
// File: clip.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "opencl_helper.h"
#include "reduce_codegen.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"clip.cl", nullptr};

/* gc2cl: kernel clip_kernel1 moved to clip.cl */

//
// Arguments    : const real_T x[]
//                int32_T n
//                real_T y[]
// Return Type  : void
//
void clip(const real_T x[], int32_T n, real_T y[])
{
  real_T *gpu_x;
  real_T *gpu_y;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 255U) / 256U;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 8ULL);
  cudaMalloc(&gpu_y, static_cast<uint64_T>(n) * 8ULL);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "clip_kernel1", dim3(grid, 1U, 1U), dim3(256U, 1U, 1U),
      {gc2cl::global_arg(gpu_x), gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(gpu_y)});
  cudaMemcpy(y, gpu_y, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
}
