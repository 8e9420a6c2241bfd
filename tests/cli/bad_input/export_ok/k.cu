// A minimal GPU-Coder-shaped translation unit the bad-input cases start from.
#include "k.h"

static __global__ void k_kernel1(float *x, int n)
{
  int i = threadIdx.x;
  if (i < n) {
    x[i] = 2.0F * x[i];
  }
}

void k(float *x, int n)
{
  float *gpu_x;
  cudaMalloc(&gpu_x, 40ULL);
  cudaMemcpy(gpu_x, x, 40ULL, cudaMemcpyHostToDevice);
  k_kernel1<<<1U, 32U>>>(gpu_x, n);
  cudaMemcpy(x, gpu_x, 40ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
}
