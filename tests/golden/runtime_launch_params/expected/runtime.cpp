//
// File: runtime.cu
//
// GPU Coder version                    : 2.0
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"runtime.cl", nullptr};

/* gc2cl: kernel runtime_kernel1 moved to runtime.cl */

/* gc2cl: kernel runtime_kernel2 moved to runtime.cl */

//
// Arguments    : int32_T n
//                real_T y[4096]
// Return Type  : void
//
void runtime(int32_T n, real_T y[4096])
{
  dim3 block;
  dim3 grid;
  real_T (*gpu_y)[4096];
  boolean_T validLaunchParams;
  cudaMalloc(&gpu_y, 32768ULL);
  // bare integers as the launch configuration
  gc2cl::launch(gc2cl_program, "runtime_kernel2", 16U, 256U, {gc2cl::global_arg(*gpu_y)});
  mwGetLaunchParameters(static_cast<real_T>(n), &grid, &block, 65535U);
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(n), &grid,
    &block, 512U, 65535U);
  for (int32_T it = 0; it < 3; it++) {
    if (validLaunchParams) {
      gc2cl::launch(gc2cl_program, "runtime_kernel1", grid, block, {gc2cl::scalar_arg<int32_T>(n),
          gc2cl::scalar_arg<int32_T>(it), gc2cl::global_arg(*gpu_y)});
    } else {
      gc2cl::launch(gc2cl_program, "runtime_kernel2", 16U, 256U, {gc2cl::global_arg(*gpu_y)});
    }
  }

  cudaMemcpy(&y[0], *gpu_y, 32768ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_y);
}
