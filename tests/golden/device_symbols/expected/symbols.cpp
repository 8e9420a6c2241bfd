//
// File: symbols.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "opencl_helper.h"
#include "symbols_types.h"
#include "MWCudaDimUtility.hpp"
static const gc2cl::ProgramRef gc2cl_program{"symbols.cl", nullptr};

// Variable Definitions
/* gc2cl: __device__ counter moved to symbols.cl */
/* gc2cl: __device__ acc moved to symbols.cl */
/* gc2cl: __device__ stats moved to symbols.cl */

// Function Declarations
/* gc2cl: scaled moved to symbols.cl */

/* gc2cl: kernel symbols_kernel1 moved to symbols.cl */

//
// Arguments    : const real_T x[]
//                int32_T n
//                real_T scale
//                int32_T *count
//                real_T out[8]
//                stats_T *s
// Return Type  : void
//
void symbols(const real_T x[], int32_T n, real_T scale, int32_T *count, real_T out[8],
             stats_T *s)
{
  real_T *gpu_x;
  stats_T init;
  int32_T zero;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 127U) / 128U;
  zero = 0;
  init.scale = scale;
  init.hits = 0;
  for (int32_T k = 0; k < 4; k++) {
    init.peak[k] = 0.0F;
  }

  cudaMalloc(&gpu_x, static_cast<uint64_T>(n) * 8ULL);
  cudaMemcpy(gpu_x, x, static_cast<uint64_T>(n) * 8ULL, cudaMemcpyHostToDevice);
  cudaMemcpyToSymbol("counter", &zero, 4ULL, 0ULL, cudaMemcpyHostToDevice);
  cudaMemcpyToSymbol("stats", &init, sizeof(stats_T), 0ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "symbols_kernel1", dim3(grid, 1U, 1U), dim3(128U, 1U, 1U),
      {gc2cl::global_arg(gpu_x), gc2cl::scalar_arg<int32_T>(n),
      gc2cl::global_arg(gc2cl::symbol_address("counter", sizeof(int32_T))),
      gc2cl::global_arg(gc2cl::symbol_address("acc", sizeof(real_T[8]))),
      gc2cl::global_arg(gc2cl::symbol_address("stats", sizeof(stats_T)))});
  cudaMemcpyFromSymbol(count, "counter", 4ULL, 0ULL, cudaMemcpyDeviceToHost);
  cudaMemcpyFromSymbol(out, "acc", 64ULL, 0ULL, cudaMemcpyDeviceToHost);
  cudaMemcpyFromSymbol(s, "stats", sizeof(stats_T), 0ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x);
}
