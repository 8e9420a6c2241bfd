#include "cuda_runtime.h"
// CUDA in a comment, "CUDA" in a string
static __global__ __launch_bounds__(256, 1) void k_kernel1(const double *x, double *y, int n, float a, float b, char c, long d)
{
  int idx = threadIdx.x; int j = threadIdx.w + blockIdx.q + blockIdx.y;
  y[j] = 0; y[static_cast<int>(static_cast<double>(static_cast<float>(x[0])))] = 1.5e-3;
  __syncthreads(); UNROLL { UNROLL { y[0] = 2; } }
  __shfl_down_sync(0xffffffffU, y[0], 1);
  FUZZ_LEFTOVER_X;
}
void host(std::vector<std::vector<int>> v, double *gpu_y)
{
  printf("x");
  cudaMemcpy(gpu_y, v.data(),
      80ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_y, v.data(), 80ULL, cudaMemcpyDeviceToDevice);
  mwLaunch(a, (b, c), {d});
  k_kernel1<<<dim3(1U, 1U, 1U), 256U>>>(gpu_y, gpu_y, 3, 1.0F, 2.0F, 'c', 5L);
  cudaFree(gpu_y); cudaFree((gpu_y));
}
