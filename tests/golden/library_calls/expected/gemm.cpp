//
// File: gemm.cu
//
// GPU Coder version                    : 2.0
//

// Include Files
#include "opencl_helper.h"
#include "rtwtypes.h"
#include "MWCudaDimUtility.hpp"
#include "cublas_v2.h"

// Function Definitions
//
// Arguments    : const real_T a[9]
//                const real_T b[9]
//                real_T c[9]
// Return Type  : void
//
void gemm(const real_T a[9], const real_T b[9], real_T c[9])
{
  real_T alpha1;
  real_T beta1;
  real_T (*gpu_a)[9];
  real_T (*gpu_b)[9];
  real_T (*gpu_c)[9];
  cudaMalloc(&gpu_c, 72ULL);
  cudaMalloc(&gpu_b, 72ULL);
  cudaMalloc(&gpu_a, 72ULL);
  cudaMemcpy(*gpu_a, &a[0], 72ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_b, &b[0], 72ULL, cudaMemcpyHostToDevice);
  alpha1 = 1.0;
  beta1 = 0.0;
  cublasDgemm(getCublasGlobalHandle(), CUBLAS_OP_N, CUBLAS_OP_N, 3, 3, 3,
              (double *)&alpha1, (double *)&(*gpu_a)[0], 3, (double *)&(*gpu_b)
              [0], 3, (double *)&beta1, (double *)&(*gpu_c)[0], 3);
  cudaMemcpy(&c[0], *gpu_c, 72ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
  cudaFree(*gpu_c);
}
