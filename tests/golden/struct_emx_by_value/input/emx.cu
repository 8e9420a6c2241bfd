//
// File: emx.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "emx_types.h"
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include "rtwtypes.h"

// Function Declarations
static __global__ void emx_kernel1(const emxArray_real_T x, const int32_T x_dim0,
  const struct0_T p, emxArray_real_T y);

static __global__ void emx_kernel2(emxArray_real_T *x);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const emxArray_real_T x
//                const int32_T x_dim0
//                const struct0_T p
//                emxArray_real_T y
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void emx_kernel1(const
  emxArray_real_T x, const int32_T x_dim0, const struct0_T p, emxArray_real_T y)
{
  int32_T i;
  i = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (i < x_dim0) {
    y.data[i] = x.data[i] * p.gain + p.offset;
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                emxArray_real_T *x
// Return Type  : void
//
static __global__ __launch_bounds__(32, 1) void emx_kernel2(emxArray_real_T *x)
{
  if (static_cast<int32_T>(mwGetGlobalThreadIndex()) < 1) {
    x->data[0] = static_cast<real_T>(x->size[0]);
  }
}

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
    emx_kernel1<<<grid, block>>>(*gpu_x, gpu_x->size[0U], *p, *gpu_y);
  }

  emx_kernel2<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(gpu_dx);
}
