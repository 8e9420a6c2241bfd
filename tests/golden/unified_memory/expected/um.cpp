//
// File: um.cu
//
// GPU Coder version                    : 2.1
// (generated with cfg.GpuConfig.MallocMode = 'unified')
//

// Include Files
#include "opencl_helper.h"
#include "um.h"
#include "MWCudaDimUtility.hpp"
#include <cstring>

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"um.cl", nullptr};

/* gc2cl: kernel um_kernel1 moved to um.cl */

/* gc2cl: kernel um_kernel2 moved to um.cl */

//
// Arguments    : const real_T x[300]
//                real_T y[300]
// Return Type  : void
//
void um(const real_T x[300], real_T y[300])
{
  real_T (*gpu_x)[300];
  real_T (*gpu_y)[300];
  cudaMallocManaged(&gpu_y, 2400ULL);
  cudaMallocManaged(&gpu_x, 2400ULL);
  std::memcpy(&(*gpu_x)[0], &x[0], 2400ULL);
  gc2cl::launch(gc2cl_program, "um_kernel1", dim3(1U, 1U, 1U), dim3(320U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_y)});
  gc2cl::launch(gc2cl_program, "um_kernel2", dim3(1U, 1U, 1U), dim3(320U, 1U, 1U),
      {gc2cl::global_arg(*gpu_y)});
  cudaDeviceSynchronize();
  std::memcpy(&y[0], &(*gpu_y)[0], 2400ULL);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
