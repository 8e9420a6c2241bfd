//
// File: weigh.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "weigh.h"
#include "clamp01.h"
#include "weigh_emxutil.h"
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"

// Function Declarations
static __global__ void weigh_kernel1(const real_T w_data[], const int32_T
  w_size[2], const real_T x_data[], const int32_T x_dim0, const int32_T n,
  real_T y_data[]);

// Function Definitions
static __global__ __launch_bounds__(512, 1) void weigh_kernel1(const real_T
  w_data[], const int32_T w_size[2], const real_T x_data[], const int32_T x_dim0,
  const int32_T n, real_T y_data[])
{
  uint64_T gStride;
  uint64_T gThreadId;
  gThreadId = mwGetGlobalThreadIndex();
  gStride = mwGetTotalThreadsLaunched();
  for (uint64_T loopIdx = gThreadId; loopIdx < static_cast<uint64_T>(n); loopIdx +=
       gStride) {
    int32_T i;
    int32_T j;
    real_T wj;
    i = static_cast<int32_T>(loopIdx % static_cast<uint64_T>(x_dim0));
    j = static_cast<int32_T>(loopIdx / static_cast<uint64_T>(x_dim0));
    wj = 0.0;
    if (j < w_size[1]) {
      wj = w_data[j];
    }

    y_data[loopIdx] = x_data[loopIdx] * wj + static_cast<real_T>(i);
  }
}

void weigh(const real_T w_data[], const int32_T w_size[2], const
           emxArray_real_T *x, emxArray_real_T *y)
{
  dim3 grid;
  dim3 block;
  real_T *gpu_w_data;
  real_T *gpu_x_data;
  real_T *gpu_y_data;
  int32_T *gpu_w_size;
  int32_T i;
  int32_T n;
  boolean_T validLaunchParams;
  cudaMalloc(&gpu_w_data, 512ULL);
  cudaMalloc(&gpu_w_size, 8ULL);
  i = y->size[0] * y->size[1];
  y->size[0] = x->size[0];
  y->size[1] = x->size[1];
  emxEnsureCapacity_real_T(y, i);
  n = x->size[0] * x->size[1];
  cudaMalloc(&gpu_x_data, static_cast<uint64_T>(n > 0 ? n : 1) * sizeof(real_T));
  cudaMalloc(&gpu_y_data, static_cast<uint64_T>(n > 0 ? n : 1) * sizeof(real_T));
  cudaMemcpy(gpu_w_data, w_data, w_size[1] * sizeof(real_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_w_size, w_size, 8ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_x_data, x->data, n * sizeof(real_T), cudaMemcpyHostToDevice);
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(n), &grid,
  &block, 1024U, 65535U);
  if (validLaunchParams) {
    weigh_kernel1<<<grid, block>>>(gpu_w_data, gpu_w_size, gpu_x_data,
      x->size[0], n, gpu_y_data);
  }

  cudaMemcpy(y->data, gpu_y_data, n * sizeof(real_T), cudaMemcpyDeviceToHost);
  cudaFree(gpu_w_data);
  cudaFree(gpu_w_size);
  cudaFree(gpu_x_data);
  cudaFree(gpu_y_data);
}
