//
// File: cm.cu
//
// creal_T comes from the export's rtwtypes.h (also defined by gc2cl_device.h) and the CUDART_*
// constants from math_constants.h, on both sides.
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "math_constants.h"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"cm.cl", nullptr};

/* gc2cl: kernel cm_kernel1 moved to cm.cl */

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
  gc2cl::launch(gc2cl_program, "cm_kernel1", dim3(1U, 1U, 1U), dim3(256U, 1U, 1U),
      {gc2cl::global_arg(*gpu_z), gc2cl::global_arg(*gpu_mag)});
  cudaMemcpy(&mag[0], *gpu_mag, 2048ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_z);
  cudaFree(*gpu_mag);
  if (mag[0] != mag[0]) {
    mag[0] = CUDART_NAN;
  }
}
