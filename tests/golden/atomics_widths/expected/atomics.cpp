//
// File: atomics.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "opencl_helper.h"
#include "atomics.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"atomics.cl", nullptr};

/* gc2cl: kernel atomics_kernel1 moved to atomics.cl */

//
// Arguments    : const int32_T x[]
//                int32_T n
//                uint32_T hist[16]
//                uint32_T counters[2]
//                unsigned long long int wide[3]
//                long long int swide[1]
//                real32_T f[]
//                real32_T fold[]
// Return Type  : void
//
void atomics(const int32_T x[], int32_T n, uint32_T hist[16], uint32_T counters[2],
             unsigned long long int wide[3], long long int swide[1], real32_T f[],
             real32_T fold[])
{
  int32_T *gpu_x;
  uint32_T *gpu_hist;
  uint32_T *gpu_counters;
  unsigned long long int *gpu_wide;
  long long int *gpu_swide;
  real32_T *gpu_f;
  real32_T *gpu_fold;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 95U) / 96U;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * sizeof(int32_T));
  cudaMalloc(&gpu_hist, 64ULL);
  cudaMalloc(&gpu_counters, 8ULL);
  cudaMalloc(&gpu_wide, 24ULL);
  cudaMalloc(&gpu_swide, 8ULL);
  cudaMalloc(&gpu_f, static_cast<uint64_T>(n) * sizeof(real32_T));
  cudaMalloc(&gpu_fold, static_cast<uint64_T>(n) * sizeof(real32_T));
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * sizeof(int32_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_hist, hist, 64ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_counters, counters, 8ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_wide, wide, 24ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_swide, swide, 8ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_f, f, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "atomics_kernel1", dim3(grid, 1U, 1U), dim3(96U, 1U, 1U),
      {gc2cl::global_arg(gpu_x), gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(gpu_hist),
      gc2cl::global_arg(gpu_counters), gc2cl::global_arg(gpu_wide), gc2cl::global_arg(gpu_swide),
      gc2cl::global_arg(gpu_f), gc2cl::global_arg(gpu_fold)});
  cudaMemcpy(hist, gpu_hist, 64ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(counters, gpu_counters, 8ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(wide, gpu_wide, 24ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(swide, gpu_swide, 8ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(f, gpu_f, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(fold, gpu_fold, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_hist);
  cudaFree(gpu_counters);
  cudaFree(gpu_wide);
  cudaFree(gpu_swide);
  cudaFree(gpu_f);
  cudaFree(gpu_fold);
}

//
// File trailer for atomics.cu
//
// [EOF]
//
