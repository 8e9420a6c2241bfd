//
// File: ns.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "opencl_helper.h"
#include "ns.h"
#include "MWCudaDimUtility.hpp"
static const gc2cl::ProgramRef gc2cl_program{"ns.cl", nullptr};

// Function Declarations
namespace coder
{
  namespace internal
  {
  }

}

// Function Definitions
//
// Arguments    : real_T v
//                real_T g
// Return Type  : real_T
//
namespace coder
{
  namespace internal
  {
    /* gc2cl: applyGain moved to ns.cl */
  }

/* gc2cl: clampUnit moved to ns.cl */
}

/* gc2cl: kernel ns_kernel1 moved to ns.cl */

//
// Arguments    : const real_T x[45]
//                real_T g
//                real_T y[45]
// Return Type  : void
//
void ns(const real_T x[45], real_T g, real_T y[45])
{
  real_T (*gpu_x)[45];
  real_T (*gpu_y)[45];
  cudaMalloc(&gpu_y, 360ULL);
  cudaMalloc(&gpu_x, 360ULL);
  cudaMemcpy(*gpu_x, &x[0], 360ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "ns_kernel1", dim3(1U, 1U, 1U), dim3(64U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::scalar_arg<real_T>(g), gc2cl::global_arg(*gpu_y)});
  cudaMemcpy(&y[0], *gpu_y, 360ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
