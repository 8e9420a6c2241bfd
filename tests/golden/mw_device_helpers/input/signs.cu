//
// File: signs.cu
//
// GPU Coder version                    : 2.1
//

// Include Files
#include "signs.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void signs_kernel1(const real_T x[33], const real32_T f[33],
  real_T sx[33], real32_T sf[33]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[33]
//                const real32_T f[33]
//                real_T sx[33]
//                real32_T sf[33]
// Return Type  : void
//
static __global__ __launch_bounds__(64, 1) void signs_kernel1(const real_T x[33],
  const real32_T f[33], real_T sx[33], real32_T sf[33])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 33) {
    sx[k] = x[k];
    sx[k] = mwGpuSign(sx[k]);
    sf[k] = mwGpuSign(f[k]);
  }
}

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
  signs_kernel1<<<dim3(1U, 1U, 1U), dim3(64U, 1U, 1U)>>>(*gpu_x, *gpu_f,
    *gpu_sx, *gpu_sf);
  cudaMemcpy(&sx[0], *gpu_sx, 264ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(&sf[0], *gpu_sf, 132ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_f);
  cudaFree(*gpu_sx);
  cudaFree(*gpu_sf);
}
