// cuSOLVER dense (cusolverDn) for translated host code, library gc2cl::solver: LU (getrf/getrs),
// Cholesky (potrf/potrs) and QR (geqrf, ormqr / unmqr for complex) in S/D/C/Z, with their
// _bufferSize queries. Today the work is done by host LAPACKE on the device data, in stream order:
// the call waits for the commands before it, reads its operands, factors, and writes the results
// and devInfo back before returning. _bufferSize answers what the solver really needs in device
// workspace (the host solver needs none; it answers 1 element so an allocation always exists), and
// a smaller Lwork or workspace is CUSOLVER_STATUS_INVALID_VALUE. devIpiv == nullptr (getrf
// without pivoting) is CUSOLVER_STATUS_NOT_SUPPORTED. Failing calls explain themselves in
// gc2cl::library_error_detail().
#ifndef GC2CL_CUSOLVER_DN_H
#define GC2CL_CUSOLVER_DN_H

#include "cuComplex.h"
#include "cublas_api.h"
#include "cusolver_common.h"
#include "gc2cl_library_detail.h"
#include "opencl_helper.h"

struct cusolverDnContext;
typedef struct cusolverDnContext* cusolverDnHandle_t;

cusolverStatus_t cusolverDnCreate(cusolverDnHandle_t* handle);
cusolverStatus_t cusolverDnDestroy(cusolverDnHandle_t handle);
// The form GPU Coder's generated cusolverCheck() calls before raiseCudaError().
void cusolverGetErrorName(cusolverStatus_t status, const char** name);
void cusolverGetErrorString(cusolverStatus_t status, const char** text);

#define GC2CL_SOLVER_DN(P, T, Q)                                                                             \
  cusolverStatus_t cusolverDn##P##getrf_bufferSize(cusolverDnHandle_t h, int m, int n, T* A, int lda,       \
                                                   int* Lwork);                                             \
  cusolverStatus_t cusolverDn##P##getrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, T* Workspace,    \
                                        int* devIpiv, int* devInfo);                                        \
  cusolverStatus_t cusolverDn##P##getrs(cusolverDnHandle_t h, cublasOperation_t trans, int n, int nrhs,     \
                                        const T* A, int lda, const int* devIpiv, T* B, int ldb,             \
                                        int* devInfo);                                                      \
  cusolverStatus_t cusolverDn##P##potrf_bufferSize(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, T* A, \
                                                   int lda, int* Lwork);                                    \
  cusolverStatus_t cusolverDn##P##potrf(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, T* A, int lda,  \
                                        T* Workspace, int Lwork, int* devInfo);                             \
  cusolverStatus_t cusolverDn##P##potrs(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, int nrhs,       \
                                        const T* A, int lda, T* B, int ldb, int* devInfo);                  \
  cusolverStatus_t cusolverDn##P##geqrf_bufferSize(cusolverDnHandle_t h, int m, int n, T* A, int lda,       \
                                                   int* Lwork);                                             \
  cusolverStatus_t cusolverDn##P##geqrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, T* TAU,          \
                                        T* Workspace, int Lwork, int* devInfo);                             \
  cusolverStatus_t cusolverDn##P##Q##_bufferSize(cusolverDnHandle_t h, cublasSideMode_t side,             \
                                                   cublasOperation_t trans, int m, int n, int k, const T* A, \
                                                   int lda, const T* tau, const T* C, int ldc, int* lwork); \
  cusolverStatus_t cusolverDn##P##Q(cusolverDnHandle_t h, cublasSideMode_t side, cublasOperation_t trans, \
                                        int m, int n, int k, const T* A, int lda, const T* tau, T* C, int ldc, \
                                        T* work, int lwork, int* devInfo);
// Q names the routine that applies Q from geqrf: ormqr (real) or unmqr (complex).
GC2CL_SOLVER_DN(S, float, ormqr)
GC2CL_SOLVER_DN(D, double, ormqr)
GC2CL_SOLVER_DN(C, cuComplex, unmqr)
GC2CL_SOLVER_DN(Z, cuDoubleComplex, unmqr)
#undef GC2CL_SOLVER_DN
#endif  // GC2CL_CUSOLVER_DN_H
