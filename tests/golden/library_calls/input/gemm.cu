//
// File: gemm.cu
//
// GPU Coder version                    : 24.1
//

// Include Files
#include "gemm.h"
#include "rtwtypes.h"
#include "MWCUBLASUtils.hpp"
#include "MWErrorCodeUtils.hpp"
#include "cublas_v2.h"
#include <cstdio>
#include <cstdlib>

// Function Declarations
static void cublasCheck(cublasStatus_t errCode, const char_T *file,
                        uint32_T b_line);

static void raiseCudaError(int32_T errCode, const char_T *file, uint32_T b_line,
  const char_T *errorName, const char_T *errorString);

// Function Definitions
//
// Arguments    : cublasStatus_t errCode
//                const char_T *file
//                uint32_T b_line
// Return Type  : void
//
static void cublasCheck(cublasStatus_t errCode, const char_T *file,
                        uint32_T b_line)
{
  const char *errName;
  const char *errString;
  if (errCode != CUBLAS_STATUS_SUCCESS) {
    cublasGetErrorName(errCode, &errName);
    cublasGetErrorString(errCode, &errString);
    raiseCudaError(errCode, file, b_line, errName, errString);
  }
}

//
// Arguments    : int32_T errCode
//                const char_T *file
//                uint32_T b_line
//                const char_T *errorName
//                const char_T *errorString
// Return Type  : void
//
static void raiseCudaError(int32_T errCode, const char_T *file, uint32_T b_line,
  const char_T *errorName, const char_T *errorString)
{
  printf("ERR[%d] %s:%s in file %s at line %d\nExiting program execution ...\n",
         errCode, errorName, errorString, file, b_line);
  exit(errCode);
}

//
// Arguments    : const real_T a[15]
//                const real_T b[10]
//                const real32_T m[15]
//                const real32_T x[5]
//                real_T c[6]
//                real32_T y[3]
// Return Type  : void
//
void gemm(const real_T a[15], const real_T b[10], const real32_T m[15],
          const real32_T x[5], real_T c[6], real32_T y[3])
{
  real_T alpha1;
  real_T beta1;
  real32_T b_alpha1;
  real32_T b_beta1;
  real_T (*gpu_a)[15];
  real_T (*gpu_b)[10];
  real_T (*gpu_c)[6];
  real32_T (*gpu_x)[5];
  real32_T (*gpu_y)[3];
  real32_T (*gpu_m)[15];
  cublasEnsureInitialization(CUBLAS_POINTER_MODE_HOST);
  cudaMalloc(&gpu_y, 12ULL);
  cudaMalloc(&gpu_m, 60ULL);
  cudaMalloc(&gpu_x, 20ULL);
  cudaMalloc(&gpu_c, 48ULL);
  cudaMalloc(&gpu_b, 80ULL);
  cudaMalloc(&gpu_a, 120ULL);
  cudaMemcpy(*gpu_a, &a[0], 120ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_b, &b[0], 80ULL, cudaMemcpyHostToDevice);
  alpha1 = 1.0;
  beta1 = 0.0;
  cublasCheck(cublasDgemm(getCublasGlobalHandle(), CUBLAS_OP_N, CUBLAS_OP_T, 3,
                          2, 5, (double *)&alpha1, (double *)&(*gpu_a)[0], 3,
                          (double *)&(*gpu_b)[0], 2, (double *)&beta1,
                          (double *)&(*gpu_c)[0], 3),
              __FILE__, __LINE__);
  cudaMemcpy(&c[0], *gpu_c, 48ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(*gpu_m, &m[0], 60ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_x, &x[0], 20ULL, cudaMemcpyHostToDevice);
  b_alpha1 = 2.0F;
  b_beta1 = 0.0F;
  cublasCheck(cublasSgemv(getCublasGlobalHandle(), CUBLAS_OP_T, 5, 3,
                          (float *)&b_alpha1, (float *)&(*gpu_m)[0], 5,
                          (float *)&(*gpu_x)[0], 1, (float *)&b_beta1,
                          (float *)&(*gpu_y)[0], 1),
              __FILE__, __LINE__);
  cudaMemcpy(&y[0], *gpu_y, 12ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_a);
  cudaFree(*gpu_b);
  cudaFree(*gpu_c);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
  cudaFree(*gpu_m);
}

//
// File trailer for gemm.cu
//
// [EOF]
//
