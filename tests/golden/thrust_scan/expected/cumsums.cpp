//
// File: cumsums.cu
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 25-Dec-2026 10:00:00
//

// Include Files
#include "opencl_helper.h"
#include "cumsums.h"
#include "MWCudaDimUtility.hpp"
#include "MWScanUtility.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"cumsums.cl", nullptr};

/* gc2cl: kernel cumsums_kernel1 moved to cumsums.cl */

//
// cumsum(x), cumsum(reshape(x, 6, 8)) along its columns, cumsum(reshape(x, 6, 8), 2, 'reverse'),
// and an integer cumsum(k).
// Arguments    : const real_T x[48]
//                const int32_T k[48]
//                real_T c1[48]
//                real_T c2[48]
//                real_T c3[48]
//                int32_T ck[48]
// Return Type  : void
//
void cumsums(const real_T x[48], const int32_T k[48], real_T c1[48], real_T c2
             [48], real_T c3[48], int32_T ck[48])
{
  static const int32_T iv[2]{ 6, 8 };

  real_T (*gpu_c1)[48];
  real_T (*gpu_c2)[48];
  real_T (*gpu_c3)[48];
  real_T (*gpu_x)[48];
  int32_T (*gpu_ck)[48];
  cudaMalloc(&gpu_ck, 192ULL);
  cudaMalloc(&gpu_c3, 384ULL);
  cudaMalloc(&gpu_c2, 384ULL);
  cudaMalloc(&gpu_c1, 384ULL);
  cudaMalloc(&gpu_x, 384ULL);
  cudaMemcpy(*gpu_x, x, 384ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_ck, k, 192ULL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "cumsums_kernel1", dim3(1U, 1U, 1U), dim3(64U, 1U, 1U),
      {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_c1), gc2cl::global_arg(*gpu_c2),
      gc2cl::global_arg(*gpu_c3)});
  mwCallThrustScan1D(&(*gpu_c1)[0], false, 48);
  mwCallThrustScanNDEdge(&(*gpu_c2)[0], 6, false, 48);
  mwCallThrustScanNDOther(&(*gpu_c3)[0], 2, &iv[0], 1, true, 48, false);
  mwCallThrustScan1D(&(*gpu_ck)[0], false, 48);
  cudaMemcpy(c1, *gpu_c1, 384ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(c2, *gpu_c2, 384ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(c3, *gpu_c3, 384ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(ck, *gpu_ck, 192ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_c1);
  cudaFree(*gpu_c2);
  cudaFree(*gpu_c3);
  cudaFree(*gpu_ck);
}

//
// File trailer for cumsums.cu
//
// [EOF]
//
