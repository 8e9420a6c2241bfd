//
// File: bc.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "bc.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void bc_kernel1(const real_T u[256], boolean_T b[256]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T u[256]
//                boolean_T b[256]
// Return Type  : void
//
static __global__ __launch_bounds__(256, 1) void bc_kernel1(const real_T u[256],
  boolean_T b[256])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 256) {
    b[i] = static_cast<boolean_T>(u[i]);
  }
}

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
  bc_kernel1<<<dim3(1U, 1U, 1U), dim3(256U, 1U, 1U)>>>(*gpu_u, *gpu_b);
  cudaMemcpy(&b[0], *gpu_b, 256ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_u);
  cudaFree(*gpu_b);
}
