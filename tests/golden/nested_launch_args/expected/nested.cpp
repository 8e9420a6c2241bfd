//
// File: nested.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"nested.cl", nullptr};

/* gc2cl: kernel nested_kernel1 moved to nested.cl */

//
// Arguments    : const real_T u[2240]
//                real_T v[2240]
//                real_T s
// Return Type  : void
//
void nested(const real_T u[2240], real_T v[2240], real_T s)
{
  real_T (*gpu_u)[2240];
  real_T (*gpu_v)[2240];
  cudaMalloc(&gpu_u, 17920ULL);
  cudaMalloc(&gpu_v, 17920ULL);
  cudaMemcpy(*gpu_u, (void *)&u[0], 17920ULL, cudaMemcpyHostToDevice);
  for (int32_T k{0}; k < 10; k++) {
    // offsets into one allocation, reinterpreted as fixed-size arrays
    gc2cl::launch(gc2cl_program, "nested_kernel1", dim3(1U, 1U, 1U), dim3(224U, 1U, 1U),
        {gc2cl::global_arg(*(real_T (*)[224]) &(*gpu_u)[k * 224]),
        gc2cl::scalar_arg<int32_T>(static_cast<int32_T>(s * 2.0) / 3 + (k + 1) * 224),
        gc2cl::global_arg(*(real_T (*)[224])&(*gpu_v)[k * 224])});
  }

  cudaMemcpy((void *)&v[0], *gpu_v, 17920ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_u);
  cudaFree(*gpu_v);
}
