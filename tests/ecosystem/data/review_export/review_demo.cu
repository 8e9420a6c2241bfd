//
// File: review_demo.cu
//
// GPU Coder version                    : 24.1
//

// Include Files
#include "review_demo.h"
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"

// Function Declarations
static __global__ void review_demo_kernel1(const real_T x[4096], real_T y[4096]);
static __global__ void review_demo_kernel2(const real_T y[4096], real_T *total);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[4096]
//                real_T y[4096]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void review_demo_kernel1(const real_T x[4096],
  real_T y[4096])
{
  uint64_T threadId;
  int32_T k;
  threadId = static_cast<uint64_T>(mwGetGlobalThreadIndexInXDimension());
  k = static_cast<int32_T>(threadId);
  if (k < 4096) {
    y[k] = fabs(x[k]) * 0.5;
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T y[4096]
//                real_T *total
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void review_demo_kernel2(const real_T y[4096],
  real_T *total)
{
  real_T v;
  int32_T k;
  k = static_cast<int32_T>(blockIdx.x * blockDim.x + threadIdx.x);
  v = y[k];
  v += __shfl_down(v, 16U);
  if (threadIdx.x == 0U) {
    atomicAdd(total, v);
  }
}

//
// Arguments    : const real_T x[4096]
//                real_T y[4096]
//                real_T *total
// Return Type  : void
//
void review_demo(const real_T x[4096], real_T y[4096], real_T *total)
{
  dim3 block;
  dim3 grid;
  real_T (*gpu_x)[4096];
  real_T (*gpu_y)[4096];
  real_T *gpu_total;
  bool validLaunchParams;
  cudaMalloc(&gpu_total, 8ULL);
  cudaMalloc(&gpu_y, 32768ULL);
  cudaMalloc(&gpu_x, 32768ULL);
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(4096LL), &grid, &block, 1024U,
    65535U);
  cudaMemcpy(gpu_x, (void *)&x[0], 32768ULL, cudaMemcpyHostToDevice);
  if (validLaunchParams) {
    review_demo_kernel1<<<grid, block>>>(*gpu_x, *gpu_y);
  }
  *total = 0.0;
  cudaMemcpy(gpu_total, total, 8ULL, cudaMemcpyHostToDevice);
  review_demo_kernel2<<<4U, 1024U>>>(*gpu_y, gpu_total);
  cudaMemcpy(&y[0], gpu_y, 32768ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(total, gpu_total, 8ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
  cudaFree(gpu_total);
}
