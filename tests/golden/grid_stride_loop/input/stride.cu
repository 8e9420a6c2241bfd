//
// File: stride.cu
//
// GPU Coder version                    : 24.1
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void stride_kernel1(const real32_T a[100000], const int32_T n,
  real32_T b[100000]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real32_T a[100000]
//                const int32_T n
//                real32_T b[100000]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void stride_kernel1(const real32_T
  a[100000], const int32_T n, real32_T b[100000])
{
  uint64_T gStride;
  uint64_T gThreadId;
  gThreadId = mwGetGlobalThreadIndex();
  gStride = mwGetTotalThreadsLaunched();
  for (uint64_T loopIdx{gThreadId}; loopIdx <= static_cast<uint64_T>(n - 1);
       loopIdx += gStride) {
    int32_T k;
    k = static_cast<int32_T>(loopIdx);
    b[k] = floorf(a[k] * 2.0F) + fabsf(a[k]);
  }
}

//
// Arguments    : const real32_T a[100000]
//                int32_T n
//                real32_T b[100000]
// Return Type  : void
//
void stride(const real32_T a[100000], int32_T n, real32_T b[100000])
{
  dim3 block;
  dim3 grid;
  real32_T (*gpu_a)[100000];
  real32_T (*gpu_b)[100000];
  boolean_T validLaunchParams;
  cudaMalloc(&gpu_b, 400000ULL);
  cudaMalloc(&gpu_a, 400000ULL);
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(n), &grid, &block,
    1024U, 65535U);
  cudaMemcpy(*gpu_a, &a[0], 400000ULL, cudaMemcpyHostToDevice);
  if (validLaunchParams) {
    stride_kernel1<<<grid, block>>>(*gpu_a, n, *gpu_b);
  }

  cudaMemcpy(&b[0], *gpu_b, 400000ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
}
