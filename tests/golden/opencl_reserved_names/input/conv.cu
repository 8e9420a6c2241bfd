//
// File: conv.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void conv_kernel1(const real32_T img[4096], const real32_T
  kernel[9], const int32_T half, real32_T local[4096]);

static __global__ void conv_kernel2(const real32_T local[4096], const real32_T
  constant, real32_T out[4096]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real32_T img[4096]
//                const real32_T kernel[9]
//                const int32_T half
//                real32_T local[4096]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void conv_kernel1(const real32_T
  img[4096], const real32_T kernel[9], const int32_T half, real32_T local[4096])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 4096) {
    real32_T acc;
    acc = 0.0F;
    for (int32_T k{0}; k < 9; k++) {
      int32_T j;
      j = (i + k) - half;
      if ((j >= 0) && (j < 4096)) {
        acc += img[j] * kernel[k];
      }
    }

    local[i] = acc;
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real32_T local[4096]
//                const real32_T constant
//                real32_T out[4096]
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void conv_kernel2(const real32_T
  local[4096], const real32_T constant, real32_T out[4096])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 4096) {
    out[i] = local[i] + constant;
  }
}

//
// Arguments    : const real32_T img[4096]
//                const real32_T kernel[9]
//                real32_T constant
//                real32_T out[4096]
// Return Type  : void
//
void conv(const real32_T img[4096], const real32_T kernel[9], real32_T constant,
          real32_T out[4096])
{
  real32_T (*gpu_img)[4096];
  real32_T (*gpu_kernel)[9];
  real32_T (*gpu_local)[4096];
  real32_T (*gpu_out)[4096];
  cudaMalloc(&gpu_out, 16384ULL);
  cudaMalloc(&gpu_local, 16384ULL);
  cudaMalloc(&gpu_kernel, 36ULL);
  cudaMalloc(&gpu_img, 16384ULL);
  cudaMemcpy(*gpu_img, &img[0], 16384ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_kernel, &kernel[0], 36ULL, cudaMemcpyHostToDevice);
  conv_kernel1<<<dim3(4U, 1U, 1U), dim3(1024U, 1U, 1U)>>>(*gpu_img, *gpu_kernel,
    4, *gpu_local);
  conv_kernel2<<<dim3(4U, 1U, 1U), dim3(1024U, 1U, 1U)>>>(*gpu_local, constant,
    *gpu_out);
  cudaMemcpy(&out[0], *gpu_out, 16384ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_img);
  cudaFree(*gpu_kernel);
  cudaFree(*gpu_local);
  cudaFree(*gpu_out);
}
