//
// File: chartsum.cu
//
// GPU Coder version                    : 24.2
//
// The reduction helpers as Stateflow emits them for chart 5 of a model: every helper, parameter
// and local spelled with the chart's prefix (c5_), the __shared__ partials inside the helper.
//

// Include Files
#include "opencl_helper.h"
#include "chartsum.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"chartsum.cl", nullptr};

/* gc2cl: c5_shflDown2 moved to chartsum.cl */

/* gc2cl: c5_threadGroupReduction moved to chartsum.cl */

/* gc2cl: c5_workGroupReduction moved to chartsum.cl */

/* gc2cl: kernel c5_eML_blk_kernel_kernel1 moved to chartsum.cl */

//
// Arguments    : const real_T x[3000]
//                real_T partial[12]
// Return Type  : void
//
void chartsum(const real_T x[3000], real_T partial[12])
{
  real_T (*gpu_x)[3000];
  real_T (*gpu_partial)[12];
  cudaMalloc(&gpu_partial, 96ULL);
  cudaMalloc(&gpu_x, 24000ULL);
  cudaMemcpy(*gpu_x, x, 24000ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "c5_eML_blk_kernel_kernel1", dim3(12U, 1U, 1U), dim3(256U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_partial)});
  cudaMemcpy(partial, *gpu_partial, 96ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_partial);
}
