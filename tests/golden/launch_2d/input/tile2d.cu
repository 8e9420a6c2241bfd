//
// File: tile2d.cu
//
// GPU Coder version                    : 1.0
//

// Include Files
#include "rtwtypes.h"

// Function Declarations
static __global__ void tile2d_kernel1(const real32_T img[307200], real32_T out
  [307200]);

// Function Definitions
//
// Arguments    : uint3 blockArg
//                uint3 gridArg
//                const real32_T img[307200]
//                real32_T out[307200]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void tile2d_kernel1(const real32_T
  img[307200], real32_T out[307200])
{
  int32_T r;
  int32_T c;
  uint32_T threadId;
  threadId = ((((gridDim.x * gridDim.y * blockIdx.z + gridDim.x * blockIdx.y) +
                blockIdx.x) * (blockDim.x * blockDim.y * blockDim.z) +
               threadIdx.z * blockDim.x * blockDim.y) + threadIdx.y * blockDim.x)
    + threadIdx.x;
  c = static_cast<int32_T>(blockDim.x * blockIdx.x + threadIdx.x);
  r = static_cast<int32_T>(blockDim.y * blockIdx.y + threadIdx.y);
  if ((r < 480) && (c < 640) && (threadId < 307200U)) {
    out[r + 480 * c] = img[r + 480 * c] * 0.5F;
  }
}

//
// Arguments    : const real32_T img[307200]
//                real32_T out[307200]
// Return Type  : void
//
void tile2d(const real32_T img[307200], real32_T out[307200])
{
  real32_T (*gpu_img)[307200];
  real32_T (*gpu_out)[307200];
  cudaMalloc(&gpu_out, 1228800ULL);
  cudaMalloc(&gpu_img, 1228800ULL);
  cudaMemcpy((void *)gpu_img, (void *)&img[0], 1228800ULL, cudaMemcpyHostToDevice);
  tile2d_kernel1<<<dim3(20U, 15U, 1U), dim3(32U, 32U, 1U)>>>(*gpu_img, *gpu_out);
  cudaMemcpy((void *)&out[0], (void *)gpu_out, 1228800ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_img);
  cudaFree(gpu_out);
}
