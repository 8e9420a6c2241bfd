//
// File: nested.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "nested.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void nested_kernel1(const real_T x[37], boolean_T b[37],
  int32_T c[37]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[37]
//                boolean_T b[37]
//                int32_T c[37]
// Return Type  : void
//
static __global__ __launch_bounds__(64, 1) void nested_kernel1(const real_T x
  [37], boolean_T b[37], int32_T c[37])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 37) {
    b[k] = static_cast<boolean_T>(static_cast<int32_T>(x[k]));
    c[k] = static_cast<int32_T>(static_cast<boolean_T>(static_cast<int32_T>(
      static_cast<real32_T>(x[k]) * 2.0F))) + static_cast<int32_T>(x[k]);
  }
}

//
// Arguments    : const real_T x[37]
//                boolean_T b[37]
//                int32_T c[37]
// Return Type  : void
//
void nested(const real_T x[37], boolean_T b[37], int32_T c[37])
{
  real_T (*gpu_x)[37];
  boolean_T (*gpu_b)[37];
  int32_T (*gpu_c)[37];
  cudaMalloc(&gpu_c, 148ULL);
  cudaMalloc(&gpu_b, 37ULL);
  cudaMalloc(&gpu_x, 296ULL);
  cudaMemcpy(*gpu_x, &x[0], 296ULL, cudaMemcpyHostToDevice);
  nested_kernel1<<<dim3(1U, 1U, 1U), dim3(64U, 1U, 1U)>>>(*gpu_x, *gpu_b,
    *gpu_c);
  cudaMemcpy(&b[0], *gpu_b, 37ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(&c[0], *gpu_c, 148ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_b);
  cudaFree(*gpu_c);
}
