//
// File: scale.cu
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : (example for gc2cl)
//

// Include Files
#include "scale.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void scale_kernel1(const real_T k, const real_T x[1024],
  real_T y[1024]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T k
//                const real_T x[1024]
//                real_T y[1024]
// Return Type  : void
//
static __global__ __launch_bounds__(512, 1) void scale_kernel1(const real_T k,
  const real_T x[1024], real_T y[1024])
{
  uint64_T threadId;
  int32_T i;
  threadId = static_cast<uint64_T>(mwGetGlobalThreadIndexInXDimension());
  i = static_cast<int32_T>(threadId);
  if (i < 1024) {
    y[i] = k * x[i];
  }
}

//
// Arguments    : const real_T x[1024]
//                real_T k
//                real_T y[1024]
// Return Type  : void
//
void scale(const real_T x[1024], real_T k, real_T y[1024])
{
  real_T (*gpu_x)[1024];
  real_T (*gpu_y)[1024];
  cudaMalloc(&gpu_y, 8192ULL);
  cudaMalloc(&gpu_x, 8192ULL);
  cudaMemcpy(gpu_x, (void *)&x[0], 8192ULL, cudaMemcpyHostToDevice);
  scale_kernel1<<<dim3(2U, 1U, 1U), dim3(512U, 1U, 1U)>>>(k, *gpu_x, *gpu_y);
  cudaMemcpy(&y[0], gpu_y, 8192ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}

//
// File trailer for scale.cu
//
// [EOF]
//
