// cuBLAS (v2 API) for translated host code, over CLBlast (library gc2cl::blas). Matrices are
// column-major as in cuBLAS; device pointers are addresses from cudaMalloc (any offset inside an
// allocation that is a multiple of the element size); every call is enqueued on the runtime's queue,
// so it is ordered with cudaMemcpy and launches like a call on CUDA's default stream.
// Host pointer mode: alpha/beta are read at the call, results (dot, nrm2, asum, i?amax) are written
// to host memory before the call returns. Device pointer mode: alpha/beta are read from device
// memory (the call waits for the stream), results go to device memory.
// Negative increments are CUBLAS_STATUS_NOT_SUPPORTED (CLBlast has none); the failing call's reason
// is in gc2cl::library_error_detail().
#ifndef GC2CL_CUBLAS_V2_H
#define GC2CL_CUBLAS_V2_H

#include "cuComplex.h"
#include "cublas_api.h"
#include "gc2cl_library_detail.h"
#include "opencl_helper.h"

cublasStatus_t cublasCreate(cublasHandle_t* handle);
cublasStatus_t cublasDestroy(cublasHandle_t handle);
cublasStatus_t cublasSetPointerMode(cublasHandle_t handle, cublasPointerMode_t mode);
cublasStatus_t cublasGetPointerMode(cublasHandle_t handle, cublasPointerMode_t* mode);
const char* cublasGetStatusName(cublasStatus_t status);
const char* cublasGetStatusString(cublasStatus_t status);
// The form GPU Coder's generated cublasCheck() calls before raiseCudaError().
void cublasGetErrorName(cublasStatus_t status, const char** name);
void cublasGetErrorString(cublasStatus_t status, const char** text);

// Level 1
#define GC2CL_BLAS_L1(P, p, T)                                                                            \
  cublasStatus_t cublas##P##axpy(cublasHandle_t h, int n, const T* alpha, const T* x, int incx, T* y,    \
                                 int incy);                                                             \
  cublasStatus_t cublas##P##copy(cublasHandle_t h, int n, const T* x, int incx, T* y, int incy);        \
  cublasStatus_t cublas##P##swap(cublasHandle_t h, int n, T* x, int incx, T* y, int incy);              \
  cublasStatus_t cublas##P##scal(cublasHandle_t h, int n, const T* alpha, T* x, int incx);              \
  cublasStatus_t cublasI##p##amax(cublasHandle_t h, int n, const T* x, int incx, int* result);          \
  cublasStatus_t cublasI##p##amin(cublasHandle_t h, int n, const T* x, int incx, int* result);
GC2CL_BLAS_L1(S, s, float)
GC2CL_BLAS_L1(D, d, double)
GC2CL_BLAS_L1(C, c, cuComplex)
GC2CL_BLAS_L1(Z, z, cuDoubleComplex)
#undef GC2CL_BLAS_L1

cublasStatus_t cublasSdot(cublasHandle_t h, int n, const float* x, int incx, const float* y, int incy, float* result);
cublasStatus_t cublasDdot(cublasHandle_t h, int n, const double* x, int incx, const double* y, int incy,
                          double* result);
cublasStatus_t cublasCdotu(cublasHandle_t h, int n, const cuComplex* x, int incx, const cuComplex* y, int incy,
                           cuComplex* result);
cublasStatus_t cublasCdotc(cublasHandle_t h, int n, const cuComplex* x, int incx, const cuComplex* y, int incy,
                           cuComplex* result);
cublasStatus_t cublasZdotu(cublasHandle_t h, int n, const cuDoubleComplex* x, int incx, const cuDoubleComplex* y,
                           int incy, cuDoubleComplex* result);
cublasStatus_t cublasZdotc(cublasHandle_t h, int n, const cuDoubleComplex* x, int incx, const cuDoubleComplex* y,
                           int incy, cuDoubleComplex* result);
cublasStatus_t cublasSnrm2(cublasHandle_t h, int n, const float* x, int incx, float* result);
cublasStatus_t cublasDnrm2(cublasHandle_t h, int n, const double* x, int incx, double* result);
cublasStatus_t cublasScnrm2(cublasHandle_t h, int n, const cuComplex* x, int incx, float* result);
cublasStatus_t cublasDznrm2(cublasHandle_t h, int n, const cuDoubleComplex* x, int incx, double* result);
cublasStatus_t cublasSasum(cublasHandle_t h, int n, const float* x, int incx, float* result);
cublasStatus_t cublasDasum(cublasHandle_t h, int n, const double* x, int incx, double* result);
cublasStatus_t cublasScasum(cublasHandle_t h, int n, const cuComplex* x, int incx, float* result);
cublasStatus_t cublasDzasum(cublasHandle_t h, int n, const cuDoubleComplex* x, int incx, double* result);

// Level 2 and 3
#define GC2CL_BLAS_L23(P, T)                                                                              \
  cublasStatus_t cublas##P##gemv(cublasHandle_t h, cublasOperation_t trans, int m, int n, const T* alpha, \
                                 const T* A, int lda, const T* x, int incx, const T* beta, T* y,         \
                                 int incy);                                                             \
  cublasStatus_t cublas##P##gemm(cublasHandle_t h, cublasOperation_t transa, cublasOperation_t transb,    \
                                 int m, int n, int k, const T* alpha, const T* A, int lda, const T* B,   \
                                 int ldb, const T* beta, T* C, int ldc);                                 \
  cublasStatus_t cublas##P##trsm(cublasHandle_t h, cublasSideMode_t side, cublasFillMode_t uplo,          \
                                 cublasOperation_t trans, cublasDiagType_t diag, int m, int n,           \
                                 const T* alpha, const T* A, int lda, T* B, int ldb);
GC2CL_BLAS_L23(S, float)
GC2CL_BLAS_L23(D, double)
GC2CL_BLAS_L23(C, cuComplex)
GC2CL_BLAS_L23(Z, cuDoubleComplex)
#undef GC2CL_BLAS_L23

cublasStatus_t cublasSger(cublasHandle_t h, int m, int n, const float* alpha, const float* x, int incx,
                          const float* y, int incy, float* A, int lda);
cublasStatus_t cublasDger(cublasHandle_t h, int m, int n, const double* alpha, const double* x, int incx,
                          const double* y, int incy, double* A, int lda);
cublasStatus_t cublasCgeru(cublasHandle_t h, int m, int n, const cuComplex* alpha, const cuComplex* x, int incx,
                           const cuComplex* y, int incy, cuComplex* A, int lda);
cublasStatus_t cublasCgerc(cublasHandle_t h, int m, int n, const cuComplex* alpha, const cuComplex* x, int incx,
                           const cuComplex* y, int incy, cuComplex* A, int lda);
cublasStatus_t cublasZgeru(cublasHandle_t h, int m, int n, const cuDoubleComplex* alpha, const cuDoubleComplex* x,
                           int incx, const cuDoubleComplex* y, int incy, cuDoubleComplex* A, int lda);
cublasStatus_t cublasZgerc(cublasHandle_t h, int m, int n, const cuDoubleComplex* alpha, const cuDoubleComplex* x,
                           int incx, const cuDoubleComplex* y, int incy, cuDoubleComplex* A, int lda);

#endif  // GC2CL_CUBLAS_V2_H
