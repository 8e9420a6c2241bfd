//
// File: lut.cu
//
// GPU Coder version                    : 2.1
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Variable Definitions
static __constant__ real_T const_table[256];
static __constant__ int32_T const_steps[4] = { 1, 2, 4, 8 };

// Function Declarations
static __global__ void lut_kernel1(const uint8_T idx[1024], real_T out[1024]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const uint8_T idx[1024]
//                real_T out[1024]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void lut_kernel1(const uint8_T idx
  [1024], real_T out[1024])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 1024) {
    out[i] = const_table[idx[i]] * static_cast<real_T>(const_steps[i & 3]);
  }
}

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
  cudaMemcpyToSymbol(const_table, table, 2048ULL, 0ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_idx, &idx[0], 1024ULL, cudaMemcpyHostToDevice);
  lut_kernel1<<<dim3(1U, 1U, 1U), dim3(1024U, 1U, 1U)>>>(*gpu_idx, *gpu_out);
  cudaMemcpy(&out[0], *gpu_out, 8192ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_idx);
  cudaFree(*gpu_out);
}
