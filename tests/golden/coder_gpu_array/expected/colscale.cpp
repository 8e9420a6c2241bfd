//
// File: colscale.cu
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 25-Dec-2026 10:00:00
//

// Include Files
#include "opencl_helper.h"
#include "colscale.h"
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include "coder_gpu_array.h"
#include "coder_array.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"colscale.cl", nullptr};

/* gc2cl: kernel colscale_kernel1 moved to colscale.cl */

/* gc2cl: kernel colscale_kernel2 moved to colscale.cl */

//
// Arguments    : const coder::array<real_T, 2U> &x
//                real_T g
//                coder::array<real_T, 2U> &y
//                coder::array<real_T, 1U> &s
// Return Type  : void
//
void colscale(const coder::array<real_T, 2U> &x, real_T g,
              coder::array<real_T, 2U> &y, coder::array<real_T, 1U> &s)
{
  coder::gpu_array<real_T, 2> gpu_x;
  coder::gpu_array<real_T, 2> gpu_y;
  coder::gpu_array<real_T, 1> gpu_s;
  dim3 block;
  dim3 grid;
  boolean_T s_outdatedOnCpu;
  boolean_T validLaunchParams;
  boolean_T y_outdatedOnCpu;
  boolean_T y_outdatedOnGpu;
  y_outdatedOnCpu = false;
  y_outdatedOnGpu = false;
  gpu_x.set_size(&x);
  arrayCopyCpuToGpu(gpu_x, x);
  y.set_size(x.size(0), x.size(1));
  gpu_y.set_size(&y);
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(x.size(0) *
    x.size(1)), &grid, &block, 1024U, 65535U);
  if (validLaunchParams) {
    gc2cl::launch(gc2cl_program, "colscale_kernel1", grid, block,
        {gc2cl::global_arg((gpu_x).data()), gc2cl::scalar_arg<int>((gpu_x).size(0)),
        gc2cl::scalar_arg<int>((gpu_x).size(1)), gc2cl::scalar_arg<real_T>(g),
        gc2cl::global_arg((gpu_y).data()), gc2cl::scalar_arg<int>((gpu_y).size(0)),
        gc2cl::scalar_arg<int>((gpu_y).size(1))});
    y_outdatedOnCpu = true;
  }

  s.set_size(x.size(1));
  gpu_s.set_size(&s);
  s_outdatedOnCpu = false;
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(x.size(1)),
    &grid, &block, 1024U, 65535U);
  if (validLaunchParams) {
    gc2cl::launch(gc2cl_program, "colscale_kernel2", grid, block,
        {gc2cl::global_arg((gpu_y).data()), gc2cl::scalar_arg<int>((gpu_y).size(0)),
        gc2cl::scalar_arg<int>((gpu_y).size(1)), gc2cl::global_arg((gpu_s).data()),
        gc2cl::scalar_arg<int>((gpu_s).size(0))});
    s_outdatedOnCpu = true;
  }

  if (y_outdatedOnCpu) {
    arrayCopyGpuToCpu(y, gpu_y);
  }

  if (s_outdatedOnCpu) {
    arrayCopyGpuToCpu(s, gpu_s);
  }

  (void)y_outdatedOnGpu;
}

//
// File trailer for colscale.cu
//
// [EOF]
//
