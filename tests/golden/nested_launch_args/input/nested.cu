//
// File: nested.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void nested_kernel1(const real_T x[224], const int32_T off,
  real_T y[224]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[224]
//                const int32_T off
//                real_T y[224]
// Return Type  : void
//
static __global__ __launch_bounds__(224, 1) void nested_kernel1(const real_T x
  [224], const int32_T off, real_T y[224])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 224) {
    y[i] = x[i] + static_cast<real_T>(off);
  }
}

//
// Arguments    : const real_T u[2240]
//                real_T v[2240]
//                real_T s
// Return Type  : void
//
void nested(const real_T u[2240], real_T v[2240], real_T s)
{
  real_T (*gpu_u)[2240];
  real_T (*gpu_v)[2240];
  cudaMalloc(&gpu_u, 17920ULL);
  cudaMalloc(&gpu_v, 17920ULL);
  cudaMemcpy(*gpu_u, (void *)&u[0], 17920ULL, cudaMemcpyHostToDevice);
  for (int32_T k{0}; k < 10; k++) {
    // offsets into one allocation, reinterpreted as fixed-size arrays
    nested_kernel1<<<dim3(1U, 1U, 1U), dim3(224U, 1U, 1U)>>>(*(real_T (*)[224])
      &(*gpu_u)[k * 224], static_cast<int32_T>(s * 2.0) / 3 + (k + 1) * 224,
      *(real_T (*)[224])&(*gpu_v)[k * 224]);
  }

  cudaMemcpy((void *)&v[0], *gpu_v, 17920ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_u);
  cudaFree(*gpu_v);
}
