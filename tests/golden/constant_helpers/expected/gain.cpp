//
// File: gain.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "rtwtypes.h"
static const gc2cl::ProgramRef gc2cl_program{"gain.cl", nullptr};

// Variable Definitions
/* gc2cl: __constant__ gain_table moved to gain.cl */
/* gc2cl: __constant__ offsets moved to gain.cl */

// Function Declarations
/* gc2cl: interp_gain moved to gain.cl */

/* gc2cl: shaped moved to gain.cl */

/* gc2cl: kernel gain_kernel1 moved to gain.cl */

/* gc2cl: kernel gain_kernel2 moved to gain.cl */

//
// Arguments    : const real_T table[64]
//                const int32_T shift[2]
//                const real_T x[]
//                int32_T n
//                real_T y[]
// Return Type  : void
//
void gain(const real_T table[64], const int32_T shift[2], const real_T x[], int32_T n,
          real_T y[])
{
  real_T *gpu_x;
  real_T *gpu_y;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 255U) / 256U;
  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 8ULL);
  cudaMalloc(&gpu_y, static_cast<uint64_T>(n) * 8ULL);
  cudaMemcpyToSymbol("gain_table", table, 512ULL, 0ULL, cudaMemcpyHostToDevice);
  cudaMemcpyToSymbol("offsets", shift, 8ULL, 0ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "gain_kernel1", dim3(grid, 1U, 1U), dim3(256U, 1U, 1U),
      {gc2cl::global_arg(gpu_x), gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(gpu_y),
      gc2cl::global_arg(gc2cl::symbol_address("gain_table", sizeof(real_T[64]))),
      gc2cl::global_arg(gc2cl::symbol_address("offsets", sizeof(int32_T[2])))});
  gc2cl::launch(gc2cl_program, "gain_kernel2", dim3(grid, 1U, 1U), dim3(256U, 1U, 1U),
      {gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(gpu_y),
      gc2cl::global_arg(gc2cl::symbol_address("gain_table", sizeof(real_T[64]))),
      gc2cl::global_arg(gc2cl::symbol_address("offsets", sizeof(int32_T[2])))});
  cudaMemcpy(y, gpu_y, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
}
