//
// File: gpu_io.cu
//
// GPU Coder version                    : 2.3
//
// Built for gpuArray inputs and outputs: x and y are device pointers, handed to the kernel as
// they are.

// Include Files
#include "opencl_helper.h"
#include "gpu_io.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"gpu_io.cl", nullptr};

/* gc2cl: kernel gpu_io_kernel1 moved to gpu_io.cl */

void gpu_io(const real_T x[256], real_T y[256])
{
  gc2cl::launch(gc2cl_program, "gpu_io_kernel1", dim3(1U, 1U, 1U), dim3(256U, 1U, 1U),
      {gc2cl::global_arg(x), gc2cl::global_arg(y)});
}
