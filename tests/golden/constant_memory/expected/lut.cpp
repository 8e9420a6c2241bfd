//
// File: lut.cu
//
// GPU Coder version                    : 2.1
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"
static const gc2cl::ProgramRef gc2cl_program{"lut.cl", nullptr};

// Variable Definitions
/* gc2cl: __constant__ const_table moved to lut.cl */
/* gc2cl: __constant__ const_steps moved to lut.cl */

// Function Declarations
/* gc2cl: kernel lut_kernel1 moved to lut.cl */

//
// Arguments    : const real_T table[256]
//                const uint8_T idx[1024]
//                real_T out[1024]
// Return Type  : void
//
void lut(const real_T table[256], const uint8_T idx[1024], real_T out[1024])
{
  uint8_T (*gpu_idx)[1024];
  real_T (*gpu_out)[1024];
  cudaMalloc(&gpu_out, 8192ULL);
  cudaMalloc(&gpu_idx, 1024ULL);
  cudaMemcpyToSymbol("const_table", table, 2048ULL, 0ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_idx, &idx[0], 1024ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "lut_kernel1", dim3(1U, 1U, 1U), dim3(1024U, 1U, 1U),
      {gc2cl::global_arg(*gpu_idx), gc2cl::global_arg(*gpu_out),
      gc2cl::global_arg(gc2cl::symbol_address("const_table", sizeof(real_T[256])))});
  cudaMemcpy(&out[0], *gpu_out, 8192ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_idx);
  cudaFree(*gpu_out);
}
