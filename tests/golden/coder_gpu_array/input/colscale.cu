//
// File: colscale.cu
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 25-Dec-2026 10:00:00
//

// Include Files
#include "colscale.h"
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include "coder_gpu_array.h"
#include "coder_array.h"

// Function Declarations
static __global__ void colscale_kernel1(const coder::gpu_array<real_T, 2> x,
  const real_T g, coder::gpu_array<real_T, 2> y);

static __global__ void colscale_kernel2(const coder::gpu_array<real_T, 2> y,
  coder::gpu_array<real_T, 1> s);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const coder::gpu_array<real_T, 2> x
//                const real_T g
//                coder::gpu_array<real_T, 2> y
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void colscale_kernel1(const coder::
  gpu_array<real_T, 2> x, const real_T g, coder::gpu_array<real_T, 2> y)
{
  uint64_T gStride;
  uint64_T gThreadId;
  uint64_T loopEnd;
  gThreadId = mwGetGlobalThreadIndex();
  gStride = mwGetTotalThreadsLaunched();
  loopEnd = static_cast<uint64_T>(x.size(0) * x.size(1) - 1);
  for (uint64_T idx{gThreadId}; idx <= loopEnd; idx += gStride) {
    int32_T i;
    i = static_cast<int32_T>(idx);
    y[i] = g * x[i] + static_cast<real_T>(i % x.size(0));
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const coder::gpu_array<real_T, 2> y
//                coder::gpu_array<real_T, 1> s
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void colscale_kernel2(const coder::
  gpu_array<real_T, 2> y, coder::gpu_array<real_T, 1> s)
{
  uint64_T gStride;
  uint64_T gThreadId;
  uint64_T loopEnd;
  gThreadId = mwGetGlobalThreadIndex();
  gStride = mwGetTotalThreadsLaunched();
  loopEnd = static_cast<uint64_T>(y.size(1) - 1);
  for (uint64_T j{gThreadId}; j <= loopEnd; j += gStride) {
    real_T acc;
    acc = 0.0;
    for (int32_T k{0}; k < y.size(0); k++) {
      acc += y[k + y.size(0) * static_cast<int32_T>(j)];
    }

    s[static_cast<int32_T>(j)] = acc;
  }
}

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
    colscale_kernel1<<<grid, block>>>(gpu_x, g, gpu_y);
    y_outdatedOnCpu = true;
  }

  s.set_size(x.size(1));
  gpu_s.set_size(&s);
  s_outdatedOnCpu = false;
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(x.size(1)),
    &grid, &block, 1024U, 65535U);
  if (validLaunchParams) {
    colscale_kernel2<<<grid, block>>>(gpu_y, gpu_s);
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
