//
// File: stencil.cu
//
// GPU Coder version                    : 1.5
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void stencil_kernel1(const real32_T in[4096], real32_T out
  [4096]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real32_T in[4096]
//                real32_T out[4096]
// Return Type  : void
//
static __global__ __launch_bounds__(256, 1) void stencil_kernel1(const real32_T
  in[4096], real32_T out[4096])
{
  __shared__ real32_T in_shared[258];
  int32_T tx;
  int32_T gx;
  tx = static_cast<int32_T>(threadIdx.x);
  gx = static_cast<int32_T>(blockDim.x * blockIdx.x + threadIdx.x);
  in_shared[tx + 1] = in[gx];
  if (tx == 0) {
    __shared__ real32_T edge[2];
    edge[0] = (gx > 0) ? in[gx - 1] : 0.0F;
    edge[1] = (gx + 256 < 4096) ? in[gx + 256] : 0.0F;
    in_shared[0] = edge[0];
    in_shared[257] = edge[1];
  }

  __syncthreads();
  out[gx] = (in_shared[tx] + in_shared[tx + 1] + in_shared[tx + 2]) / 3.0F;
}

//
// Arguments    : const real32_T in[4096]
//                real32_T out[4096]
// Return Type  : void
//
void stencil(const real32_T in[4096], real32_T out[4096])
{
  real32_T (*gpu_in)[4096];
  real32_T (*gpu_out)[4096];
  cudaMalloc(&gpu_out, 16384ULL);
  cudaMalloc(&gpu_in, 16384ULL);
  cudaMemcpy(*gpu_in, &in[0], 16384ULL, cudaMemcpyHostToDevice);
  stencil_kernel1<<<dim3(16U, 1U, 1U), dim3(256U, 1U, 1U)>>>(*gpu_in, *gpu_out);
  cudaMemcpy(&out[0], *gpu_out, 16384ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_in);
  cudaFree(*gpu_out);
}
