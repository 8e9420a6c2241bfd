//
// File: sortidx.cu
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 25-Dec-2026 10:00:00
//

// Include Files
#include "opencl_helper.h"
#include "sortidx.h"
#include "MWCudaDimUtility.hpp"
#include "MWSortFunctors.h"
#include "MWSortWithIndexUtility.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"sortidx.cl", nullptr};

/* gc2cl: kernel sortidx_kernel1 moved to sortidx.cl */

//
// [y, yidx] = sort(floor(2*x)/2 reshaped 6x8, 2, 'descend'), [ks, kidx] = sort(k reshaped 6x8).
// Arguments    : const real_T x[48]
//                const int32_T k[48]
//                real_T y[48]
//                real_T yidx[48]
//                int32_T ks[48]
//                real_T kidx[48]
// Return Type  : void
//
void sortidx(const real_T x[48], const int32_T k[48], real_T y[48], real_T yidx
             [48], int32_T ks[48], real_T kidx[48])
{
  int32_T inDims[2];
  real_T (*gpu_x)[48];
  real_T (*gpu_y)[48];
  real_T (*gpu_yidx)[48];
  real_T (*gpu_kidx)[48];
  int32_T (*gpu_ks)[48];
  cudaMalloc(&gpu_kidx, 384ULL);
  cudaMalloc(&gpu_ks, 192ULL);
  cudaMalloc(&gpu_yidx, 384ULL);
  cudaMalloc(&gpu_y, 384ULL);
  cudaMalloc(&gpu_x, 384ULL);
  cudaMemcpy(*gpu_x, x, 384ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "sortidx_kernel1", dim3(1U, 1U, 1U), dim3(64U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_y)});
  inDims[0] = 6;
  inDims[1] = 8;
  thrustSortImplWithIndex(&(*gpu_y)[0], &(*gpu_yidx)[0], 2, &inDims[0], 2, 'd',
    false);
  cudaMemcpy(*gpu_ks, k, 192ULL, cudaMemcpyHostToDevice);
  thrustSortImplWithIndex(&(*gpu_ks)[0], &(*gpu_kidx)[0], 2, &inDims[0], 1, 'a',
    false);
  cudaMemcpy(y, *gpu_y, 384ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(yidx, *gpu_yidx, 384ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(ks, *gpu_ks, 192ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(kidx, *gpu_kidx, 384ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
  cudaFree(*gpu_yidx);
  cudaFree(*gpu_ks);
  cudaFree(*gpu_kidx);
}

//
// File trailer for sortidx.cu
//
// [EOF]
//
