//
// File: accum.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __device__ real_T atomicOpreal_T(real_T *address, real_T value);

static __global__ void accum_kernel1(const real_T x[10000], real_T total[1],
  int32_T count[1], real32_T fsum[1]);

// Function Definitions
//
// Arguments    : real_T *address
//                real_T value
// Return Type  : real_T
//
static __device__ real_T atomicOpreal_T(real_T *address, real_T value)
{
  unsigned long long int *address_as_up;
  unsigned long long int old;
  unsigned long long int assumed;
  address_as_up = (unsigned long long int *)address;
  old = *address_as_up;
  do {
    assumed = old;
    old = atomicCAS(address_as_up, assumed, __double_as_longlong(value +
      __longlong_as_double(old)));
  } while (assumed != old);

  return __longlong_as_double(old);
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[10000]
//                real_T total[1]
//                int32_T count[1]
//                real32_T fsum[1]
// Return Type  : void
//
static __global__ __launch_bounds__(512, 1) void accum_kernel1(const real_T x
  [10000], real_T total[1], int32_T count[1], real32_T fsum[1])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 10000) {
    if (x[i] > 0.0) {
      atomicOpreal_T(&total[0], x[i]);
      atomicAdd(&count[0], 1);
      atomicAdd(&fsum[0], static_cast<real32_T>(x[i]));
    }
  }
}

//
// Arguments    : const real_T x[10000]
//                real_T *total
//                int32_T *count
//                real32_T *fsum
// Return Type  : void
//
void accum(const real_T x[10000], real_T *total, int32_T *count, real32_T *fsum)
{
  real_T (*gpu_x)[10000];
  real_T (*gpu_total)[1];
  int32_T (*gpu_count)[1];
  real32_T (*gpu_fsum)[1];
  cudaMalloc(&gpu_fsum, 4ULL);
  cudaMalloc(&gpu_count, 4ULL);
  cudaMalloc(&gpu_total, 8ULL);
  cudaMalloc(&gpu_x, 80000ULL);
  *total = 0.0;
  *count = 0;
  *fsum = 0.0F;
  cudaMemcpy(*gpu_x, &x[0], 80000ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_total, total, 8ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_count, count, 4ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_fsum, fsum, 4ULL, cudaMemcpyHostToDevice);
  accum_kernel1<<<dim3(20U, 1U, 1U), dim3(512U, 1U, 1U)>>>(*gpu_x, *gpu_total,
    *gpu_count, *gpu_fsum);
  cudaMemcpy(total, *gpu_total, 8ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(count, *gpu_count, 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(fsum, *gpu_fsum, 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_total);
  cudaFree(*gpu_count);
  cudaFree(*gpu_fsum);
}
