//
// File: bi.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void bi_kernel1(const real_T x[1024], const int32_T n, real_T
  y[1024]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[1024]
//                const int32_T n
//                real_T y[1024]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void bi_kernel1(const real_T x
  [1024], const int32_T n, real_T y[1024])
{
  uint64_T gThreadId{mwGetGlobalThreadIndex()};
  int32_T k{static_cast<int32_T>(gThreadId)};
  if (k < n) {
    real_T tmp[3]{0.0, 1.0, 2.0};
    real_T acc{0.0};
    boolean_T exitg1{false};
    int32_T j{0};
    while ((!exitg1) && (j < 3)) {
      acc += tmp[j] * x[k];
      if (acc > 1.0E+6) {
        exitg1 = true;
      } else {
        j++;
      }
    }

    for (int32_T b_i{0}; b_i < 2; b_i++) {
      for (uint32_T c{0U}; c < 2U; c++) {
        acc += static_cast<real_T>(b_i) * static_cast<real_T>(c);
      }
    }

    y[k] = acc;
  }
}

//
// Arguments    : const real_T x[1024]
//                int32_T n
//                real_T y[1024]
// Return Type  : void
//
void bi(const real_T x[1024], int32_T n, real_T y[1024])
{
  real_T (*gpu_x)[1024];
  real_T (*gpu_y)[1024];
  cudaMalloc(&gpu_y, 8192ULL);
  cudaMalloc(&gpu_x, 8192ULL);
  cudaMemcpy(*gpu_x, &x[0], 8192ULL, cudaMemcpyHostToDevice);
  bi_kernel1<<<dim3(1U, 1U, 1U), dim3(1024U, 1U, 1U)>>>(*gpu_x, n, *gpu_y);
  cudaMemcpy(&y[0], *gpu_y, 8192ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
