//
// File: reduce.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"reduce.cl", nullptr};

/* gc2cl: shflDown2 moved to reduce.cl */

/* gc2cl: threadGroupReduction moved to reduce.cl */

/* gc2cl: kernel coder_reduce0 moved to reduce.cl */

/* gc2cl: kernel reduce_kernel1 moved to reduce.cl */

//
// Arguments    : const real32_T x[4096]
// Return Type  : real32_T
//
real32_T reduce(const real32_T x[4096])
{
  real32_T (*gpu_x)[4096];
  real32_T (*gpu_out)[1];
  real32_T out;
  cudaMalloc(&gpu_out, 4ULL);
  cudaMalloc(&gpu_x, 16384ULL);
  cudaMemcpy(*gpu_x, &x[0], 16384ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "reduce_kernel1", dim3(1U, 1U, 1U), dim3(32U, 1U, 1U),
      {gc2cl::global_arg(*gpu_out)});
  /* gc2cl: kernel coder_reduce0 is not translated (see the report) */
  gc2cl::launch(gc2cl_program, "coder_reduce0", dim3(4U, 1U, 1U), dim3(1024U, 1U, 1U), {});
  cudaMemcpy(&out, *gpu_out, 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_out);
  return out;
}
