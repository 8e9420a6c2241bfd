//
// File: signs.cu
//
// GPU Coder version                    : 2.1
//

// Include Files
#include "opencl_helper.h"
#include "signs.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"signs.cl", nullptr};

/* gc2cl: kernel signs_kernel1 moved to signs.cl */

//
// Arguments    : const real_T x[33]
//                const real32_T f[33]
//                real_T sx[33]
//                real32_T sf[33]
// Return Type  : void
//
void signs(const real_T x[33], const real32_T f[33], real_T sx[33], real32_T sf
           [33])
{
  real_T (*gpu_x)[33];
  real32_T (*gpu_f)[33];
  real_T (*gpu_sx)[33];
  real32_T (*gpu_sf)[33];
  cudaMalloc(&gpu_sf, 132ULL);
  cudaMalloc(&gpu_sx, 264ULL);
  cudaMalloc(&gpu_f, 132ULL);
  cudaMalloc(&gpu_x, 264ULL);
  cudaMemcpy(*gpu_x, &x[0], 264ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_f, &f[0], 132ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "signs_kernel1", dim3(1U, 1U, 1U), dim3(64U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_f), gc2cl::global_arg(*gpu_sx),
      gc2cl::global_arg(*gpu_sf)});
  cudaMemcpy(&sx[0], *gpu_sx, 264ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(&sf[0], *gpu_sf, 132ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_f);
  cudaFree(*gpu_sx);
  cudaFree(*gpu_sf);
}
