//
// File: reduce.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "opencl_helper.h"
#include "reduce.h"
#include "MWCudaDimUtility.hpp"
static const gc2cl::ProgramRef gc2cl_program{"reduce.cl", nullptr};

// Function Declarations
namespace coder
{
  namespace gpucoder
  {
    namespace internal
    {
    }
  }
}

// Function Definitions
//
// Arguments    : unsigned int input1
//                unsigned int input2
// Return Type  : unsigned int
//
namespace coder
{
  namespace gpucoder
  {
    namespace internal
    {
      /* gc2cl: maxFunc_device moved to reduce.cl */
    }
  }
}

/* gc2cl: b_threadGroupReduction moved to reduce.cl */

/* gc2cl: b_workGroupReduction moved to reduce.cl */

/* gc2cl: kernel reduce_int_kernel moved to reduce.cl */

/* gc2cl: kernel reduce_real_kernel moved to reduce.cl */

/* gc2cl: shflDown1 moved to reduce.cl */

/* gc2cl: shflDown1 moved to reduce.cl */

/* gc2cl: shflDown2 moved to reduce.cl */

/* gc2cl: threadGroupReduction moved to reduce.cl */

/* gc2cl: threadGroupReduction moved to reduce.cl */

/* gc2cl: workGroupReduction moved to reduce.cl */

/* gc2cl: workGroupReduction moved to reduce.cl */

//
// Arguments    : const real_T x_data[]
//                const int32_T x_size[1]
//                const int32_T y_data[]
//                uint32_T block
//                real_T partial[4097]
//                int32_T *total
//                uint32_T *largest
// Return Type  : void
//
void reduce(const real_T x_data[], const int32_T x_size[1], const int32_T y_data[],
            uint32_T block, real_T partial[4097], int32_T *total, uint32_T *largest)
{
  real_T *gpu_x_data;
  real_T *gpu_partial;
  int32_T *gpu_y_data;
  int32_T *gpu_total;
  uint32_T *gpu_largest;
  uint32_T grid;
  grid = (static_cast<uint32_T>(x_size[0]) + block - 1U) / block;
  cudaMalloc(&gpu_x_data, static_cast<uint64_T>(x_size[0]) * sizeof(real_T));
  cudaMalloc(&gpu_y_data, static_cast<uint64_T>(x_size[0]) * sizeof(int32_T));
  cudaMalloc(&gpu_partial, static_cast<uint64_T>(grid) * sizeof(real_T));
  cudaMalloc(&gpu_total, 4ULL);
  cudaMalloc(&gpu_largest, 4ULL);
  cudaMemcpy(gpu_x_data, x_data, static_cast<uint64_T>(x_size[0]) * sizeof(real_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_y_data, y_data, static_cast<uint64_T>(x_size[0]) * sizeof(int32_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_total, total, 4ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(gpu_largest, largest, 4ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "reduce_real_kernel", dim3(grid, 1U, 1U), dim3(block, 1U, 1U),
      {gc2cl::global_arg(gpu_x_data), gc2cl::scalar_arg<int32_T>(x_size[0]),
      gc2cl::global_arg(gpu_partial)});
  gc2cl::launch(gc2cl_program, "reduce_int_kernel", dim3(grid, 1U, 1U), dim3(block, 1U, 1U),
      {gc2cl::global_arg(gpu_y_data), gc2cl::scalar_arg<int32_T>(x_size[0]),
      gc2cl::global_arg(gpu_total), gc2cl::global_arg(gpu_largest)});
  cudaMemcpy(partial, gpu_partial, static_cast<uint64_T>(grid) * sizeof(real_T),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(total, gpu_total, 4ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(largest, gpu_largest, 4ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_x_data);
  cudaFree(gpu_y_data);
  cudaFree(gpu_partial);
  cudaFree(gpu_total);
  cudaFree(gpu_largest);
}

//
// File trailer for reduce.cu
//
// [EOF]
//
