//
// File: ns.cu
//
// GPU Coder version                    : 2.2
//

// Include Files
#include "ns.h"
#include "MWCudaDimUtility.hpp"

// Function Declarations
namespace coder
{
  namespace internal
  {
    static __device__ real_T applyGain(real_T v, real_T g);
  }

  static __device__ real_T clampUnit(real_T v);
}

static __global__ void ns_kernel1(const real_T x[45], real_T g, real_T y[45]);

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
    static __device__ real_T applyGain(real_T v, real_T g)
    {
      return v * g;
    }
  }

  //
  // Arguments    : real_T v
  // Return Type  : real_T
  //
  static __device__ real_T clampUnit(real_T v)
  {
    real_T r;
    if (v > 1.0) {
      r = 1.0;
    } else if (v < -1.0) {
      r = -1.0;
    } else {
      r = v;
    }

    return r;
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T x[45]
//                real_T g
//                real_T y[45]
// Return Type  : void
//
static __global__ __launch_bounds__(64, 1) void ns_kernel1(const real_T x[45],
  real_T g, real_T y[45])
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 45) {
    y[k] = coder::clampUnit(coder::internal::
      applyGain(x[k], g));
  }
}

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
  ns_kernel1<<<dim3(1U, 1U, 1U), dim3(64U, 1U, 1U)>>>(*gpu_x, g, *gpu_y);
  cudaMemcpy(&y[0], *gpu_y, 360ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
