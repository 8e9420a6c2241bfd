//
// File: half_ops.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "opencl_helper.h"
#include "half_ops.h"
#include "MWCudaDimUtility.hpp"

// Type Definitions
struct emxArray___half {
  __half *data;
  int32_T *size;
  int32_T allocatedSize;
  int32_T numDimensions;
  boolean_T canFreeData;
};

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"half_ops.cl", nullptr};

/* gc2cl: kernel half_ops_kernel1 moved to half_ops.cl */

/* gc2cl: kernel half_ops_kernel2 moved to half_ops.cl */

/* gc2cl: kernel half_ops_kernel3 moved to half_ops.cl */

/* gc2cl: kernel half_ops_kernel4 moved to half_ops.cl */

/* gc2cl: kernel half_ops_kernel5 moved to half_ops.cl */

//
// Arguments    : const real32_T a[]
//                const real_T b[]
//                int32_T n
//                __half a_h[]
//                __half b_h[]
//                __half sq[]
//                __half sum[]
//                __half quot[]
// Return Type  : void
//
void half_ops(const real32_T a[], const real_T b[], int32_T n, __half a_h[],
              __half b_h[], __half sq[], __half sum[], __half quot[])
{
  emxArray___half gpu_b_h;
  real32_T *gpu_a;
  real_T *gpu_b;
  __half *gpu_a_h;
  __half *gpu_sq;
  __half *gpu_sum;
  __half *gpu_quot;
  uint32_T grid;
  grid = (static_cast<uint32_T>(n) + 127U) / 128U;
  cudaMalloc(&gpu_a, static_cast<uint64_T>(n) * sizeof(real32_T));
  cudaMalloc(&gpu_b, static_cast<uint64_T>(n) * sizeof(real_T));
  cudaMalloc(&gpu_a_h, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMalloc(&gpu_b_h.data, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMalloc(&gpu_sq, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMalloc(&gpu_sum, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMalloc(&gpu_quot, static_cast<uint64_T>(n) * sizeof(__half));
  cudaMemcpy(gpu_a, a, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_b, b, static_cast<uint64_T>(n) * sizeof(real_T),
             cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "half_ops_kernel1", dim3(grid, 1U, 1U), dim3(128U, 1U, 1U),
      {gc2cl::global_arg(gpu_a), gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(gpu_a_h)});
  gc2cl::launch(gc2cl_program, "half_ops_kernel2", dim3(grid, 1U, 1U), dim3(128U, 1U, 1U),
      {gc2cl::global_arg(gpu_b), gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg((gpu_b_h).data)});
  gc2cl::launch(gc2cl_program, "half_ops_kernel3", dim3(grid, 1U, 1U), dim3(128U, 1U, 1U),
      {gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(gpu_sq)});
  gc2cl::launch(gc2cl_program, "half_ops_kernel4", dim3(grid, 1U, 1U), dim3(128U, 1U, 1U),
      {gc2cl::global_arg((gpu_b_h).data), gc2cl::global_arg(gpu_a_h), gc2cl::scalar_arg<int32_T>(n),
      gc2cl::global_arg(gpu_sq)});
  gc2cl::launch(gc2cl_program, "half_ops_kernel5", dim3(grid, 1U, 1U), dim3(128U, 1U, 1U),
      {gc2cl::global_arg(gpu_a_h), gc2cl::global_arg(gpu_b_h.data), gc2cl::scalar_arg<int32_T>(n),
      gc2cl::global_arg(gpu_sum), gc2cl::global_arg(gpu_quot)});
  cudaMemcpy(a_h, gpu_a_h, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(b_h, gpu_b_h.data, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(sq, gpu_sq, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(sum, gpu_sum, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(quot, gpu_quot, static_cast<uint64_T>(n) * sizeof(__half),
             cudaMemcpyDeviceToHost);
  cudaFree(gpu_a);
  cudaFree(gpu_b);
  cudaFree(gpu_a_h);
  cudaFree(gpu_b_h.data);
  cudaFree(gpu_sq);
  cudaFree(gpu_sum);
  cudaFree(gpu_quot);
}

//
// File trailer for half_ops.cu
//
// [EOF]
//
