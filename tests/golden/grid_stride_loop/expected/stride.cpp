//
// File: stride.cu
//
// GPU Coder version                    : 24.1
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"stride.cl", nullptr};

/* gc2cl: kernel stride_kernel1 moved to stride.cl */

//
// Arguments    : const real32_T a[100000]
//                int32_T n
//                real32_T b[100000]
// Return Type  : void
//
void stride(const real32_T a[100000], int32_T n, real32_T b[100000])
{
  dim3 block;
  dim3 grid;
  real32_T (*gpu_a)[100000];
  real32_T (*gpu_b)[100000];
  boolean_T validLaunchParams;
  cudaMalloc(&gpu_b, 400000ULL);
  cudaMalloc(&gpu_a, 400000ULL);
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(n), &grid, &block,
    1024U, 65535U);
  cudaMemcpy(*gpu_a, &a[0], 400000ULL, cudaMemcpyHostToDevice);
  if (validLaunchParams) {
    gc2cl::launch(gc2cl_program, "stride_kernel1", grid, block, {gc2cl::global_arg(*gpu_a),
        gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(*gpu_b)});
  }

  cudaMemcpy(&b[0], *gpu_b, 400000ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
}
