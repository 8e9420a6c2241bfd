//
// File: half_ops.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "half_ops.h"
#include "MWCudaDimUtility.hpp"

// Type Definitions
struct emxArray___half {
  __half *data;
  int32_T *size;
  int32_T allocatedSize;
  int32_T numDimensions;
  boolean_T canFreeData;
};

// Function Declarations
static __global__ void half_ops_kernel1(const real32_T a[], const int32_T n,
  __half a_h[]);
static __global__ void half_ops_kernel2(const real_T b[], const int32_T n,
  emxArray___half b_h);
static __global__ void half_ops_kernel3(const int32_T n, __half sq[]);
static __global__ void half_ops_kernel4(const emxArray___half b_h, const __half
  a_h[], const int32_T n, __half sq[]);
static __global__ void half_ops_kernel5(const __half a_h[], const __half b_h[],
  const int32_T n, __half sum[], __half quot[]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real32_T a[]
//                const int32_T n
//                __half a_h[]
// Return Type  : void
//
static __global__ __launch_bounds__(128, 1) void half_ops_kernel1(const real32_T
  a[], const int32_T n, __half a_h[])
{
  uint64_T threadId;
  int32_T i;
  threadId = static_cast<uint64_T>(mwGetGlobalThreadIndexInXDimension());
  i = static_cast<int32_T>(threadId);
  if (i < n) {
    a_h[i] = static_cast<__half>(a[i]);
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T b[]
//                const int32_T n
//                emxArray___half b_h
// Return Type  : void
//
static __global__ __launch_bounds__(128, 1) void half_ops_kernel2(const real_T
  b[], const int32_T n, emxArray___half b_h)
{
  uint64_T loopEnd;
  uint64_T threadId;
  uint64_T threadStride;
  threadId = static_cast<uint64_T>(mwGetGlobalThreadIndexInXDimension());
  threadStride = mwGetTotalThreadsLaunched();
  loopEnd = static_cast<uint64_T>(n - 1);
  for (uint64_T idx{threadId}; idx <= loopEnd; idx += threadStride) {
    int32_T i;
    i = static_cast<int32_T>(idx);
    b_h.data[i] = static_cast<__half>(b[i]);
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const int32_T n
//                __half sq[]
// Return Type  : void
//
static __global__ __launch_bounds__(128, 1) void half_ops_kernel3(const int32_T
  n, __half sq[])
{
  uint64_T threadId;
  int32_T i;
  threadId = static_cast<uint64_T>(mwGetGlobalThreadIndexInXDimension());
  i = static_cast<int32_T>(threadId);
  if (i < n) {
    sq[i] = __float2half(0.0F);
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const emxArray___half b_h
//                const __half a_h[]
//                const int32_T n
//                __half sq[]
// Return Type  : void
//
static __global__ __launch_bounds__(128, 1) void half_ops_kernel4(const
  emxArray___half b_h, const __half a_h[], const int32_T n, __half sq[])
{
  uint64_T loopEnd;
  uint64_T threadId;
  uint64_T threadStride;
  threadId = static_cast<uint64_T>(mwGetGlobalThreadIndexInXDimension());
  threadStride = mwGetTotalThreadsLaunched();
  loopEnd = static_cast<uint64_T>(n - 1);
  for (uint64_T idx{threadId}; idx <= loopEnd; idx += threadStride) {
    int32_T i;
    __half h;
    i = static_cast<int32_T>(idx);
    h = b_h.data[i];
    sq[i] = (a_h[i] - h) * (a_h[i] - h);
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const __half a_h[]
//                const __half b_h[]
//                const int32_T n
//                __half sum[]
//                __half quot[]
// Return Type  : void
//
static __global__ __launch_bounds__(128, 1) void half_ops_kernel5(const __half
  a_h[], const __half b_h[], const int32_T n, __half sum[], __half quot[])
{
  uint64_T threadId;
  int32_T i;
  threadId = static_cast<uint64_T>(mwGetGlobalThreadIndexInXDimension());
  i = static_cast<int32_T>(threadId);
  if (i < n) {
    sum[i] = __hadd(a_h[i], b_h[i]);
    quot[i] = __hdiv(a_h[i], b_h[i]);
  }
}

//
// Arguments    : const real32_T a[]
//                const real_T b[]
//                int32_T n
//                __half a_h[]
//                __half b_h[]
//                __half sq[]
//                __half sum[]
//                __half quot[]
// Return Type  : void
//
void half_ops(const real32_T a[], const real_T b[], int32_T n, __half a_h[],
              __half b_h[], __half sq[], __half sum[], __half quot[])
{
  emxArray___half gpu_b_h;
  real32_T *gpu_a;
  real_T *gpu_b;
  __half *gpu_a_h;
  __half *gpu_sq;
  __half *gpu_sum;
  __half *gpu_quot;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 127U) / 128U;
  cudaMalloc(&gpu_a, static_cast<uint64_T>(n) * sizeof(real32_T));
  cudaMalloc(&gpu_b, static_cast<uint64_T>(n) * sizeof(real_T));
  cudaMalloc(&gpu_a_h, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMalloc(&gpu_b_h.data, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMalloc(&gpu_sq, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMalloc(&gpu_sum, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMalloc(&gpu_quot, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMemcpy(gpu_a, a, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_b, b, static_cast<uint64_T>(n) * sizeof(real_T),
             cudaMemcpyHostToDevice);
  half_ops_kernel1<<<dim3(grid, 1U, 1U), dim3(128U, 1U, 1U)>>>(gpu_a, n, gpu_a_h);
  half_ops_kernel2<<<dim3(grid, 1U, 1U), dim3(128U, 1U, 1U)>>>(gpu_b, n, gpu_b_h);
  half_ops_kernel3<<<dim3(grid, 1U, 1U), dim3(128U, 1U, 1U)>>>(n, gpu_sq);
  half_ops_kernel4<<<dim3(grid, 1U, 1U), dim3(128U, 1U, 1U)>>>(gpu_b_h, gpu_a_h,
    n, gpu_sq);
  half_ops_kernel5<<<dim3(grid, 1U, 1U), dim3(128U, 1U, 1U)>>>(gpu_a_h,
    gpu_b_h.data, n, gpu_sum, gpu_quot);
  cudaMemcpy(a_h, gpu_a_h, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(b_h, gpu_b_h.data, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(sq, gpu_sq, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(sum, gpu_sum, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(quot, gpu_quot, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaFree(gpu_a);
  cudaFree(gpu_b);
  cudaFree(gpu_a_h);
  cudaFree(gpu_b_h.data);
  cudaFree(gpu_sq);
  cudaFree(gpu_sum);
  cudaFree(gpu_quot);
}

//
// File trailer for half_ops.cu
//
// [EOF]
//
