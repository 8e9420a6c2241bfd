//
// File: gate.cu
//
// A verify test case, not GPU Coder output: the second kernel runs only for inputs above 500, a
// magnitude none of the fixed runs draws (they stay within [-10, 10] or at edge values), as a
// domain check in generated code would gate it. The coverage search must find such an input.
//

// Include Files
#include "gate.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static __global__ void gate_kernel1(const real_T x[64], real_T y[64]);
static __global__ void gate_kernel2(real_T y[64]);

// Function Definitions
static __global__ __launch_bounds__(64, 1) void gate_kernel1(const real_T x[64],
  real_T y[64])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 64) {
    y[k] = x[k] + 1.0;
  }
}

static __global__ __launch_bounds__(64, 1) void gate_kernel2(real_T y[64])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 64) {
    y[k] = y[k] * 0.5 - 3.0;
  }
}

void gate(const real_T x[64], real_T y[64])
{
  real_T (*gpu_x)[64];
  real_T (*gpu_y)[64];
  cudaMalloc(&gpu_y, 512ULL);
  cudaMalloc(&gpu_x, 512ULL);
  cudaMemcpy(*gpu_x, &x[0], 512ULL, cudaMemcpyHostToDevice);
  gate_kernel1<<<dim3(1U, 1U, 1U), dim3(64U, 1U, 1U)>>>(*gpu_x, *gpu_y);
  if ((x[0] > 500.0) && (x[0] < 1.0E+6)) {
    gate_kernel2<<<dim3(1U, 1U, 1U), dim3(64U, 1U, 1U)>>>(*gpu_y);
  }

  cudaMemcpy(&y[0], *gpu_y, 512ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
