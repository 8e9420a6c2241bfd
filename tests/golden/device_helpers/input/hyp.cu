//
// File: hyp.cu
//
// GPU Coder version                    : 2.1
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"
#include <cmath>

// Function Declarations
static __device__ real_T rt_hypotd_snf(real_T u0, real_T u1);

static __global__ void hyp_kernel1(const real_T a[1000], const real_T b[1000],
  real_T c[1000]);

// Function Definitions
//
// Arguments    : real_T u0
//                real_T u1
// Return Type  : real_T
//
static __device__ real_T rt_hypotd_snf(real_T u0, real_T u1)
{
  real_T a;
  real_T y;
  a = fabs(u0);
  y = fabs(u1);
  if (a < y) {
    a /= y;
    y *= sqrt(a * a + 1.0);
  } else if (a > y) {
    y /= a;
    y = a * sqrt(y * y + 1.0);
  } else if (!isnan(y)) {
    y = a * 1.4142135623730951;
  }

  return y;
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T a[1000]
//                const real_T b[1000]
//                real_T c[1000]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void hyp_kernel1(const real_T a
  [1000], const real_T b[1000], real_T c[1000])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 1000) {
    if (isinf(a[i]) || isnan(b[i])) {
      c[i] = CUDART_NAN;
    } else {
      c[i] = rt_hypotd_snf(a[i], b[i]) + floor(atan2(b[i], a[i])) + fmod(a[i],
        2.0) + pow(b[i], 2.0) + fmax(a[i], fmin(b[i], CUDART_INF));
    }
  }
}

//
// Arguments    : const real_T a[1000]
//                const real_T b[1000]
//                real_T c[1000]
// Return Type  : void
//
void hyp(const real_T a[1000], const real_T b[1000], real_T c[1000])
{
  real_T (*gpu_a)[1000];
  real_T (*gpu_b)[1000];
  real_T (*gpu_c)[1000];
  cudaMalloc(&gpu_c, 8000ULL);
  cudaMalloc(&gpu_b, 8000ULL);
  cudaMalloc(&gpu_a, 8000ULL);
  cudaMemcpy(*gpu_a, &a[0], 8000ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_b, &b[0], 8000ULL, cudaMemcpyHostToDevice);
  hyp_kernel1<<<dim3(1U, 1U, 1U), dim3(1024U, 1U, 1U)>>>(*gpu_a, *gpu_b, *gpu_c);
  cudaMemcpy(&c[0], *gpu_c, 8000ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
  cudaFree(*gpu_c);
}
