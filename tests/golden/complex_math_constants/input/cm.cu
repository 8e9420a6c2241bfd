//
// File: cm.cu
//
// creal_T comes from the export's rtwtypes.h (also defined by gc2cl_device.h) and the CUDART_*
// constants from math_constants.h, on both sides.
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "MWCudaDimUtility.hpp"
#include "math_constants.h"
#include "rtwtypes.h"

// Function Declarations
static __global__ void cm_kernel1(const creal_T z[256], real_T mag[256]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const creal_T z[256]
//                real_T mag[256]
// Return Type  : void
//
static __global__ __launch_bounds__(256, 1) void cm_kernel1(const creal_T z[256],
  real_T mag[256])
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < 256) {
    mag[i] = z[i].re * z[i].re + z[i].im * z[i].im;
    if (mag[i] > 1.0E+300) {
      mag[i] = CUDART_INF;
    }
  }
}

//
// Arguments    : const creal_T z[256]
//                real_T mag[256]
// Return Type  : void
//
void cm(const creal_T z[256], real_T mag[256])
{
  creal_T (*gpu_z)[256];
  real_T (*gpu_mag)[256];
  cudaMalloc(&gpu_mag, 2048ULL);
  cudaMalloc(&gpu_z, 4096ULL);
  cudaMemcpy(*gpu_z, &z[0], 4096ULL, cudaMemcpyHostToDevice);
  cm_kernel1<<<dim3(1U, 1U, 1U), dim3(256U, 1U, 1U)>>>(*gpu_z, *gpu_mag);
  cudaMemcpy(&mag[0], *gpu_mag, 2048ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_z);
  cudaFree(*gpu_mag);
  if (mag[0] != mag[0]) {
    mag[0] = CUDART_NAN;
  }
}
