//
// File: bc.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "opencl_helper.h"
#include "bc.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"bc.cl", nullptr};

/* gc2cl: kernel bc_kernel1 moved to bc.cl */

//
// Arguments    : const real_T u[256]
//                boolean_T b[256]
// Return Type  : void
//
void bc(const real_T u[256], boolean_T b[256])
{
  real_T (*gpu_u)[256];
  boolean_T (*gpu_b)[256];
  cudaMalloc(&gpu_b, 256ULL);
  cudaMalloc(&gpu_u, 2048ULL);
  cudaMemcpy(*gpu_u, &u[0], 2048ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "bc_kernel1", dim3(1U, 1U, 1U), dim3(256U, 1U, 1U),
      {gc2cl::global_arg(*gpu_u), gc2cl::global_arg(*gpu_b)});
  cudaMemcpy(&b[0], *gpu_b, 256ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_u);
  cudaFree(*gpu_b);
}
