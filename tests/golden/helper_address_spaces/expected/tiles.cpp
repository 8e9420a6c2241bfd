//
// File: tiles.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"
static const gc2cl::ProgramRef gc2cl_program{"tiles.cl", nullptr};

// Variable Definitions
/* gc2cl: __constant__ weights moved to tiles.cl */

// Function Declarations
/* gc2cl: dot3 moved to tiles.cl */

/* gc2cl: smooth_at moved to tiles.cl */

/* gc2cl: accumulate moved to tiles.cl */

/* gc2cl: kernel tiles_kernel1 moved to tiles.cl */

//
// Arguments    : const real32_T x[]
//                int32_T n
//                real32_T y[]
// Return Type  : void
//
void tiles(const real32_T x[], int32_T n, real32_T y[])
{
  real32_T *gpu_x;
  real32_T *gpu_y;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 63U) / 64U;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 4ULL);
  cudaMalloc(&gpu_y, static_cast<uint64_T>(n) * 4ULL);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "tiles_kernel1", dim3(grid, 1U, 1U), dim3(64U, 1U, 1U),
      {gc2cl::global_arg(gpu_x), gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(gpu_y)});
  cudaMemcpy(y, gpu_y, static_cast<uint64_T>(n) * 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
}
