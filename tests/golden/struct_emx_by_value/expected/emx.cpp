//
// File: emx.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "opencl_helper.h"
#include "emx_types.h"
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include "rtwtypes.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"emx.cl", nullptr};

/* gc2cl: kernel emx_kernel1 moved to emx.cl */

/* gc2cl: kernel emx_kernel2 moved to emx.cl */

//
// Arguments    : const emxArray_real_T *x
//                const struct0_T *p
//                emxArray_real_T *y
// Return Type  : void
//
void emx(emxArray_real_T *gpu_x, const struct0_T *p, emxArray_real_T *gpu_y,
         emxArray_real_T *gpu_dx)
{
  dim3 block;
  dim3 grid;
  boolean_T validLaunchParams;
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(gpu_x->size[0]),
    &grid, &block, 1024U, 65535U);
  if (validLaunchParams) {
    gc2cl::launch(gc2cl_program, "emx_kernel1", grid, block, {gc2cl::global_arg((*gpu_x).data),
        gc2cl::scalar_arg<int32_T>(gpu_x->size[0U]), gc2cl::scalar_arg<struct0_T>(*p),
        gc2cl::global_arg((*gpu_y).data)});
  }

  gc2cl::launch(gc2cl_program, "emx_kernel2", dim3(1U, 1U, 1U), dim3(32U, 1U, 1U),
      {gc2cl::global_arg(gc2cl::resident_emx_data(gpu_dx)),
      gc2cl::global_arg(gc2cl::resident_emx_size(gpu_dx))});
}
