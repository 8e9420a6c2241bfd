//
// File: um.cu
//
// GPU Coder version                    : 2.1
// (generated with cfg.GpuConfig.MallocMode = 'unified')
//

// Include Files
#include "um.h"
#include "MWCudaDimUtility.hpp"
#include <cstring>

// Function Declarations
static __global__ void um_kernel1(const real_T x[300], real_T y[300]);
static __global__ void um_kernel2(real_T y[300]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[300]
//                real_T y[300]
// Return Type  : void
//
static __global__ __launch_bounds__(320, 1) void um_kernel1(const real_T x[300],
  real_T y[300])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 300) {
    y[k] = x[k] * x[k] - 1.0;
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                real_T y[300]
// Return Type  : void
//
static __global__ __launch_bounds__(320, 1) void um_kernel2(real_T y[300])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 300) {
    y[k] += static_cast<real_T>(k);
  }
}

//
// Arguments    : const real_T x[300]
//                real_T y[300]
// Return Type  : void
//
void um(const real_T x[300], real_T y[300])
{
  real_T (*gpu_x)[300];
  real_T (*gpu_y)[300];
  cudaMallocManaged(&gpu_y, 2400ULL);
  cudaMallocManaged(&gpu_x, 2400ULL);
  std::memcpy(&(*gpu_x)[0], &x[0], 2400ULL);
  um_kernel1<<<dim3(1U, 1U, 1U), dim3(320U, 1U, 1U)>>>(*gpu_x, *gpu_y);
  um_kernel2<<<dim3(1U, 1U, 1U), dim3(320U, 1U, 1U)>>>(*gpu_y);
  cudaDeviceSynchronize();
  std::memcpy(&y[0], &(*gpu_y)[0], 2400ULL);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
