//
// small.cu: a GPU-Coder-shaped translation unit for the CLI tests.
//
#include "small.h"
#include "rtwtypes.h"

// Function Declarations
static __global__ void small_kernel1(const real_T x[16], real_T y[16]);

// Function Definitions
static __global__ __launch_bounds__(32, 1) void small_kernel1(const real_T x[16],
  real_T y[16])
{
  int32_T i;
  i = static_cast<int32_T>(threadIdx.x);
  if (i < 16) {
    // y = 2 * x (a comment with threadIdx.x inside)
    y[i] = 2.0 * x[i];
  }
}

void small(const real_T x[16], real_T y[16])
{
  real_T (*gpu_x)[16];
  real_T (*gpu_y)[16];
  cudaMalloc(&gpu_y, 128ULL);
  cudaMalloc(&gpu_x, 128ULL);
  cudaMemcpy(*gpu_x, (void *)&x[0], 128ULL, cudaMemcpyHostToDevice);
  small_kernel1<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(*gpu_x,
    *gpu_y);
  cudaMemcpy(&y[0], *gpu_y, 128ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
