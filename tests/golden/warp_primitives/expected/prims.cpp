//
// File: prims.cu
//
// Hand-written CUDA in GPU Coder's style, using the warp primitives directly.
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"prims.cl", nullptr};

/* gc2cl: kernel prims_kernel1 moved to prims.cl */

void prims(const real32_T x[], const int32_T y[], const real_T z[], int32_T n,
           uint32_T block, real32_T sum[], int32_T bcast[], int32_T scan[], real_T seg[],
           uint32_T vote[], uint32_T active[])
{
  real32_T *gpu_x;
  int32_T *gpu_y;
  real_T *gpu_z;
  real32_T *gpu_sum;
  int32_T *gpu_bcast;
  int32_T *gpu_scan;
  real_T *gpu_seg;
  uint32_T *gpu_vote;
  uint32_T *gpu_active;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + block - 1U) / block;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_y, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_z, static_cast<uint64_T>(n) * 8ULL);
  cudaMalloc(&gpu_sum, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_bcast, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_scan, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_seg, static_cast<uint64_T>(n) * 8ULL);
  cudaMalloc(&gpu_vote, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_active, static_cast<uint64_T>(n) * 4ULL);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_y, y, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_z, z, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "prims_kernel1", dim3(grid, 1U, 1U), dim3(block, 1U, 1U),
      {gc2cl::global_arg(gpu_x), gc2cl::global_arg(gpu_y), gc2cl::global_arg(gpu_z),
      gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(gpu_sum), gc2cl::global_arg(gpu_bcast),
      gc2cl::global_arg(gpu_scan), gc2cl::global_arg(gpu_seg), gc2cl::global_arg(gpu_vote),
      gc2cl::global_arg(gpu_active)});
  cudaMemcpy(sum, gpu_sum, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(bcast, gpu_bcast, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(scan, gpu_scan, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(seg, gpu_seg, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(vote, gpu_vote, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(active, gpu_active, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
  cudaFree(gpu_z);
  cudaFree(gpu_sum);
  cudaFree(gpu_bcast);
  cudaFree(gpu_scan);
  cudaFree(gpu_seg);
  cudaFree(gpu_vote);
  cudaFree(gpu_active);
}
