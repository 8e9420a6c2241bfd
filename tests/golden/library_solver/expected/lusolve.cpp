//
// File: lusolve.cu
//
// GPU Coder version                    : 24.1
//

// Include Files
#include "opencl_helper.h"
#include "lusolve.h"
#include "rtwtypes.h"
#include "MWCUSOLVERUtils.hpp"
#include "MWErrorCodeUtils.hpp"
#include "cusolverDn.h"
#include <cstdio>
#include <cstdlib>

// Function Declarations
static void cusolverCheck(cusolverStatus_t errCode, const char_T *file,
                          uint32_T b_line);

static void raiseCudaError(int32_T errCode, const char_T *file, uint32_T b_line,
  const char_T *errorName, const char_T *errorString);

// Function Definitions
//
// Arguments    : cusolverStatus_t errCode
//                const char_T *file
//                uint32_T b_line
// Return Type  : void
//
static void cusolverCheck(cusolverStatus_t errCode, const char_T *file,
                          uint32_T b_line)
{
  const char *errName;
  const char *errString;
  if (errCode != CUSOLVER_STATUS_SUCCESS) {
    cusolverGetErrorName(errCode, &errName);
    cusolverGetErrorString(errCode, &errString);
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
// Arguments    : const real_T A[25]
//                const real_T B[5]
//                real_T x[5]
// Return Type  : int32_T
//
int32_T lusolve(const real_T A[25], const real_T B[5], real_T x[5])
{
  int32_T cpu_info;
  real_T (*gpu_A)[25];
  real_T (*gpu_B)[5];
  int32_T (*gpu_ipiv)[5];
  int32_T *gpu_info;
  cusolverEnsureInitialization();
  cudaMalloc(&gpu_info, 4ULL);
  cudaMalloc(&gpu_ipiv, 20ULL);
  cudaMalloc(&gpu_B, 40ULL);
  cudaMalloc(&gpu_A, 200ULL);
  cudaMemcpy(*gpu_A, &A[0], 200ULL, cudaMemcpyHostToDevice);
  cudaMemcpy(*gpu_B, &B[0], 40ULL, cudaMemcpyHostToDevice);
  cusolverCheck(cusolverDnDgetrf_bufferSize(getCuSolverGlobalHandle(), 5, 5,
                                            (double *)&(*gpu_A)[0], 5,
                                            getCuSolverWorkspaceReq()),
                __FILE__, __LINE__);
  setCuSolverWorkspaceTypeSize(8);
  cusolverInitWorkspace();
  cusolverCheck(cusolverDnDgetrf(getCuSolverGlobalHandle(), 5, 5,
                                 (double *)&(*gpu_A)[0], 5,
                                 static_cast<real_T *>(getCuSolverWorkspaceBuff()),
                                 &(*gpu_ipiv)[0], gpu_info),
                __FILE__, __LINE__);
  cudaMemcpy(&cpu_info, gpu_info, 4ULL, cudaMemcpyDeviceToHost);
  if (cpu_info == 0) {
    cusolverCheck(cusolverDnDgetrs(getCuSolverGlobalHandle(), CUBLAS_OP_N, 5, 1,
                                   (double *)&(*gpu_A)[0], 5, &(*gpu_ipiv)[0],
                                   (double *)&(*gpu_B)[0], 5, gpu_info),
                  __FILE__, __LINE__);
    cudaMemcpy(&x[0], *gpu_B, 40ULL, cudaMemcpyDeviceToHost);
  }
  cudaFree(*gpu_A);
  cudaFree(*gpu_B);
  cudaFree(*gpu_ipiv);
  cudaFree(gpu_info);
  return cpu_info;
}

//
// File trailer for lusolve.cu
//
// [EOF]
//
