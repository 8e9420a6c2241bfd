// cusolverDn.h for the CPU reference: the cuSOLVER dense subset helper_runtime/include/cusolverDn.h
// translates (getrf/getrs, potrf/potrs, geqrf, ormqr / unmqr, their _bufferSize queries, S/D/C/Z)
// over LAPACKE on host memory. devInfo is LAPACK's info, as in cuSOLVER (0, -i for a bad argument
// i, i > 0 for a singular or non-positive-definite pivot). The host solver needs no workspace:
// _bufferSize answers 1 element, so an allocation always exists. The reference links -llapacke
// when an export calls cusolver.
#ifndef GC2CL_REFERENCE_CUSOLVER_DN_H
#define GC2CL_REFERENCE_CUSOLVER_DN_H
#define GC2CL_CUSOLVER_DN_H  // helper_runtime/include's translated cusolverDn.h must not follow

// LAPACKE's complex arguments as std::complex, the layout of cuComplex.
#include <complex>
#include <type_traits>
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include "cuComplex.h"
#include "cublas_api.h"
#include "cuda_reference.h"
#include "cusolver_common.h"

struct cusolverDnContext {
  int unused = 0;
};
typedef struct cusolverDnContext* cusolverDnHandle_t;

inline cusolverStatus_t cusolverDnCreate(cusolverDnHandle_t* handle) {
  if (handle == nullptr) return CUSOLVER_STATUS_INVALID_VALUE;
  *handle = new cusolverDnContext();
  return CUSOLVER_STATUS_SUCCESS;
}
inline cusolverStatus_t cusolverDnDestroy(cusolverDnHandle_t handle) {
  if (handle == nullptr) return CUSOLVER_STATUS_NOT_INITIALIZED;
  delete handle;
  return CUSOLVER_STATUS_SUCCESS;
}
inline void cusolverGetErrorName(cusolverStatus_t status, const char** name) {
  if (name == nullptr) return;
  switch (status) {
    case CUSOLVER_STATUS_SUCCESS: *name = "CUSOLVER_STATUS_SUCCESS"; return;
    case CUSOLVER_STATUS_NOT_INITIALIZED: *name = "CUSOLVER_STATUS_NOT_INITIALIZED"; return;
    case CUSOLVER_STATUS_ALLOC_FAILED: *name = "CUSOLVER_STATUS_ALLOC_FAILED"; return;
    case CUSOLVER_STATUS_INVALID_VALUE: *name = "CUSOLVER_STATUS_INVALID_VALUE"; return;
    case CUSOLVER_STATUS_ARCH_MISMATCH: *name = "CUSOLVER_STATUS_ARCH_MISMATCH"; return;
    case CUSOLVER_STATUS_MAPPING_ERROR: *name = "CUSOLVER_STATUS_MAPPING_ERROR"; return;
    case CUSOLVER_STATUS_EXECUTION_FAILED: *name = "CUSOLVER_STATUS_EXECUTION_FAILED"; return;
    case CUSOLVER_STATUS_INTERNAL_ERROR: *name = "CUSOLVER_STATUS_INTERNAL_ERROR"; return;
    case CUSOLVER_STATUS_MATRIX_TYPE_NOT_SUPPORTED: *name = "CUSOLVER_STATUS_MATRIX_TYPE_NOT_SUPPORTED"; return;
    case CUSOLVER_STATUS_NOT_SUPPORTED: *name = "CUSOLVER_STATUS_NOT_SUPPORTED"; return;
  }
  *name = "CUSOLVER_STATUS_UNKNOWN";
}
inline void cusolverGetErrorString(cusolverStatus_t status, const char** text) { cusolverGetErrorName(status, text); }

namespace gc2cl_ref {
namespace solver {

static_assert(sizeof(lapack_int) == sizeof(int), "devIpiv is int: LAPACKE must use 32-bit integers");

inline char trans_char(cublasOperation_t op) { return op == CUBLAS_OP_N ? 'N' : op == CUBLAS_OP_T ? 'T' : 'C'; }
inline char uplo_char(cublasFillMode_t uplo) { return uplo == CUBLAS_FILL_MODE_UPPER ? 'U' : 'L'; }
inline long long matrix_elems(int rows, int cols, int ld) {
  return rows <= 0 || cols <= 0 ? 0 : static_cast<long long>(cols - 1) * ld + rows;
}
// Operands lie in device memory, as on CUDA.
template <class T> bool on_device(const T* p, long long elems) {
  return elems <= 0 || device_range_ok(p, static_cast<std::size_t>(elems) * sizeof(T));
}

// cuSOLVER answers a bad argument as a status (and, where LAPACK would, in devInfo too).
inline cusolverStatus_t bad_argument(int* info, int which) {
  if (on_device(info, 1)) *info = -which;
  return CUSOLVER_STATUS_INVALID_VALUE;
}
inline cusolverStatus_t done(int* info, lapack_int value) {
  if (!on_device(info, 1)) return CUSOLVER_STATUS_EXECUTION_FAILED;
  *info = static_cast<int>(value);
  return CUSOLVER_STATUS_SUCCESS;
}

// cuSOLVER factors a matrix holding NaN like any other; LAPACKE's high-level routines would refuse
// it (a negative return naming the array), so every call switches that check off first.
inline void no_nan_check() { LAPACKE_set_nancheck(0); }

// LAPACKE in four precisions under one name each.
using cf = std::complex<float>;
using cd = std::complex<double>;
template <class T> struct Lapack;
#define GC2CL_REF_LAPACK(T, L, p, Q)                                                                          \
  template <> struct Lapack<T> {                                                                              \
    static lapack_int getrf(int m, int n, T* a, int lda, int* ipiv) {                                        \
      no_nan_check();                                                                                         \
      return LAPACKE_##p##getrf(LAPACK_COL_MAJOR, m, n, reinterpret_cast<L*>(a), lda, ipiv);                 \
    }                                                                                                         \
    static lapack_int getrs(char t, int n, int nrhs, const T* a, int lda, const int* ipiv, T* b, int ldb) {   \
      no_nan_check();                                                                                         \
      return LAPACKE_##p##getrs(LAPACK_COL_MAJOR, t, n, nrhs, reinterpret_cast<const L*>(a), lda, ipiv,      \
                                reinterpret_cast<L*>(b), ldb);                                                \
    }                                                                                                         \
    static lapack_int potrf(char u, int n, T* a, int lda) {                                                   \
      no_nan_check();                                                                                         \
      return LAPACKE_##p##potrf(LAPACK_COL_MAJOR, u, n, reinterpret_cast<L*>(a), lda);                       \
    }                                                                                                         \
    static lapack_int potrs(char u, int n, int nrhs, const T* a, int lda, T* b, int ldb) {                    \
      no_nan_check();                                                                                         \
      return LAPACKE_##p##potrs(LAPACK_COL_MAJOR, u, n, nrhs, reinterpret_cast<const L*>(a), lda,            \
                                reinterpret_cast<L*>(b), ldb);                                                \
    }                                                                                                         \
    static lapack_int geqrf(int m, int n, T* a, int lda, T* tau) {                                            \
      no_nan_check();                                                                                         \
      return LAPACKE_##p##geqrf(LAPACK_COL_MAJOR, m, n, reinterpret_cast<L*>(a), lda,                        \
                                reinterpret_cast<L*>(tau));                                                   \
    }                                                                                                         \
    static lapack_int ormqr(char s, char t, int m, int n, int k, const T* a, int lda, const T* tau, T* c,     \
                            int ldc) {                                                                        \
      no_nan_check();                                                                                         \
      return LAPACKE_##p##Q(LAPACK_COL_MAJOR, s, t, m, n, k, reinterpret_cast<const L*>(a), lda,             \
                            reinterpret_cast<const L*>(tau), reinterpret_cast<L*>(c), ldc);                   \
    }                                                                                                         \
  };
GC2CL_REF_LAPACK(float, float, s, ormqr)
GC2CL_REF_LAPACK(double, double, d, ormqr)
GC2CL_REF_LAPACK(cuComplex, cf, c, unmqr)
GC2CL_REF_LAPACK(cuDoubleComplex, cd, z, unmqr)
#undef GC2CL_REF_LAPACK

inline cusolverStatus_t buffer_size(cusolverDnHandle_t h, int* lwork) {
  if (h == nullptr) return CUSOLVER_STATUS_NOT_INITIALIZED;
  if (lwork == nullptr) return CUSOLVER_STATUS_INVALID_VALUE;
  *lwork = 1;
  return CUSOLVER_STATUS_SUCCESS;
}

template <class T> cusolverStatus_t getrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, int* ipiv, int* info) {
  if (h == nullptr) return CUSOLVER_STATUS_NOT_INITIALIZED;
  if (m < 0) return bad_argument(info, 1);
  if (n < 0) return bad_argument(info, 2);
  if (lda < (m > 1 ? m : 1)) return bad_argument(info, 4);
  if (ipiv == nullptr) return CUSOLVER_STATUS_NOT_SUPPORTED;  // as the translation: no unpivoted LU
  if (!on_device(A, matrix_elems(m, n, lda)) || !on_device(ipiv, m < n ? m : n)) return CUSOLVER_STATUS_EXECUTION_FAILED;
  if (m == 0 || n == 0) return done(info, 0);
  return done(info, Lapack<T>::getrf(m, n, A, lda, ipiv));
}
template <class T> cusolverStatus_t getrs(cusolverDnHandle_t h, cublasOperation_t trans, int n, int nrhs, const T* A,
                                          int lda, const int* ipiv, T* B, int ldb, int* info) {
  if (h == nullptr) return CUSOLVER_STATUS_NOT_INITIALIZED;
  if (trans != CUBLAS_OP_N && trans != CUBLAS_OP_T && trans != CUBLAS_OP_C) return bad_argument(info, 1);
  if (n < 0) return bad_argument(info, 2);
  if (nrhs < 0) return bad_argument(info, 3);
  if (lda < (n > 1 ? n : 1)) return bad_argument(info, 5);
  if (ldb < (n > 1 ? n : 1)) return bad_argument(info, 8);
  if (!on_device(A, matrix_elems(n, n, lda)) || !on_device(ipiv, n) || !on_device(B, matrix_elems(n, nrhs, ldb)))
    return CUSOLVER_STATUS_EXECUTION_FAILED;
  if (n == 0 || nrhs == 0) return done(info, 0);
  // LAPACK's real routines take 'C' as 'T', as cuSOLVER's do.
  return done(info, Lapack<T>::getrs(trans_char(trans), n, nrhs, A, lda, ipiv, B, ldb));
}
template <class T> cusolverStatus_t potrf(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, T* A, int lda, int* info) {
  if (h == nullptr) return CUSOLVER_STATUS_NOT_INITIALIZED;
  if (uplo != CUBLAS_FILL_MODE_LOWER && uplo != CUBLAS_FILL_MODE_UPPER) return bad_argument(info, 1);
  if (n < 0) return bad_argument(info, 2);
  if (lda < (n > 1 ? n : 1)) return bad_argument(info, 4);
  if (!on_device(A, matrix_elems(n, n, lda))) return CUSOLVER_STATUS_EXECUTION_FAILED;
  if (n == 0) return done(info, 0);
  return done(info, Lapack<T>::potrf(uplo_char(uplo), n, A, lda));
}
template <class T> cusolverStatus_t potrs(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, int nrhs, const T* A,
                                          int lda, T* B, int ldb, int* info) {
  if (h == nullptr) return CUSOLVER_STATUS_NOT_INITIALIZED;
  if (uplo != CUBLAS_FILL_MODE_LOWER && uplo != CUBLAS_FILL_MODE_UPPER) return bad_argument(info, 1);
  if (n < 0) return bad_argument(info, 2);
  if (nrhs < 0) return bad_argument(info, 3);
  if (lda < (n > 1 ? n : 1)) return bad_argument(info, 5);
  if (ldb < (n > 1 ? n : 1)) return bad_argument(info, 7);
  if (!on_device(A, matrix_elems(n, n, lda)) || !on_device(B, matrix_elems(n, nrhs, ldb)))
    return CUSOLVER_STATUS_EXECUTION_FAILED;
  if (n == 0 || nrhs == 0) return done(info, 0);
  return done(info, Lapack<T>::potrs(uplo_char(uplo), n, nrhs, A, lda, B, ldb));
}
template <class T> cusolverStatus_t geqrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, T* tau, int* info) {
  if (h == nullptr) return CUSOLVER_STATUS_NOT_INITIALIZED;
  if (m < 0) return bad_argument(info, 1);
  if (n < 0) return bad_argument(info, 2);
  if (lda < (m > 1 ? m : 1)) return bad_argument(info, 4);
  if (!on_device(A, matrix_elems(m, n, lda)) || !on_device(tau, m < n ? m : n)) return CUSOLVER_STATUS_EXECUTION_FAILED;
  if (m == 0 || n == 0) return done(info, 0);
  return done(info, Lapack<T>::geqrf(m, n, A, lda, tau));
}
template <class T> cusolverStatus_t ormqr(cusolverDnHandle_t h, cublasSideMode_t side, cublasOperation_t trans, int m,
                                          int n, int k, const T* A, int lda, const T* tau, T* C, int ldc, int* info) {
  if (h == nullptr) return CUSOLVER_STATUS_NOT_INITIALIZED;
  constexpr bool complex = std::is_same_v<T, cuComplex> || std::is_same_v<T, cuDoubleComplex>;
  const cublasOperation_t adjoint = complex ? CUBLAS_OP_C : CUBLAS_OP_T;  // ormqr takes T, unmqr C
  const int order = side == CUBLAS_SIDE_LEFT ? m : n;
  if (side != CUBLAS_SIDE_LEFT && side != CUBLAS_SIDE_RIGHT) return bad_argument(info, 1);
  if (trans != CUBLAS_OP_N && trans != adjoint) return bad_argument(info, 2);
  if (m < 0) return bad_argument(info, 3);
  if (n < 0) return bad_argument(info, 4);
  if (k < 0 || k > order) return bad_argument(info, 5);
  if (lda < (order > 1 ? order : 1)) return bad_argument(info, 7);
  if (ldc < (m > 1 ? m : 1)) return bad_argument(info, 10);
  if (!on_device(A, matrix_elems(order, k, lda)) || !on_device(tau, k) || !on_device(C, matrix_elems(m, n, ldc)))
    return CUSOLVER_STATUS_EXECUTION_FAILED;
  if (m == 0 || n == 0 || k == 0) return done(info, 0);
  return done(info, Lapack<T>::ormqr(side == CUBLAS_SIDE_LEFT ? 'L' : 'R', trans_char(trans), m, n, k, A, lda, tau,
                                      C, ldc));
}

}  // namespace solver
}  // namespace gc2cl_ref

#define GC2CL_REF_SOLVER(P, T, Q)                                                                                 \
  inline cusolverStatus_t cusolverDn##P##getrf_bufferSize(cusolverDnHandle_t h, int, int, T*, int, int* Lwork) {  \
    return gc2cl_ref::solver::buffer_size(h, Lwork);                                                              \
  }                                                                                                               \
  inline cusolverStatus_t cusolverDn##P##getrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, T*,             \
                                               int* devIpiv, int* devInfo) {                                      \
    return gc2cl_ref::solver::getrf(h, m, n, A, lda, devIpiv, devInfo);                                           \
  }                                                                                                               \
  inline cusolverStatus_t cusolverDn##P##getrs(cusolverDnHandle_t h, cublasOperation_t trans, int n, int nrhs,    \
                                               const T* A, int lda, const int* devIpiv, T* B, int ldb,            \
                                               int* devInfo) {                                                    \
    return gc2cl_ref::solver::getrs(h, trans, n, nrhs, A, lda, devIpiv, B, ldb, devInfo);                         \
  }                                                                                                               \
  inline cusolverStatus_t cusolverDn##P##potrf_bufferSize(cusolverDnHandle_t h, cublasFillMode_t, int, T*, int,   \
                                                          int* Lwork) {                                           \
    return gc2cl_ref::solver::buffer_size(h, Lwork);                                                              \
  }                                                                                                               \
  inline cusolverStatus_t cusolverDn##P##potrf(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, T* A, int lda, \
                                               T*, int, int* devInfo) {                                           \
    return gc2cl_ref::solver::potrf(h, uplo, n, A, lda, devInfo);                                                 \
  }                                                                                                               \
  inline cusolverStatus_t cusolverDn##P##potrs(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, int nrhs,      \
                                               const T* A, int lda, T* B, int ldb, int* devInfo) {                \
    return gc2cl_ref::solver::potrs(h, uplo, n, nrhs, A, lda, B, ldb, devInfo);                                   \
  }                                                                                                               \
  inline cusolverStatus_t cusolverDn##P##geqrf_bufferSize(cusolverDnHandle_t h, int, int, T*, int, int* Lwork) {  \
    return gc2cl_ref::solver::buffer_size(h, Lwork);                                                              \
  }                                                                                                               \
  inline cusolverStatus_t cusolverDn##P##geqrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, T* TAU, T*,     \
                                               int, int* devInfo) {                                               \
    return gc2cl_ref::solver::geqrf(h, m, n, A, lda, TAU, devInfo);                                               \
  }                                                                                                               \
  inline cusolverStatus_t cusolverDn##P##Q##_bufferSize(cusolverDnHandle_t h, cublasSideMode_t, cublasOperation_t, \
                                                        int, int, int, const T*, int, const T*, const T*, int,    \
                                                        int* lwork) {                                             \
    return gc2cl_ref::solver::buffer_size(h, lwork);                                                              \
  }                                                                                                               \
  inline cusolverStatus_t cusolverDn##P##Q(cusolverDnHandle_t h, cublasSideMode_t side, cublasOperation_t trans,  \
                                           int m, int n, int k, const T* A, int lda, const T* tau, T* C, int ldc, \
                                           T*, int, int* devInfo) {                                               \
    return gc2cl_ref::solver::ormqr(h, side, trans, m, n, k, A, lda, tau, C, ldc, devInfo);                       \
  }
// Q names the routine that applies Q from geqrf: ormqr (real) or unmqr (complex).
GC2CL_REF_SOLVER(S, float, ormqr)
GC2CL_REF_SOLVER(D, double, ormqr)
GC2CL_REF_SOLVER(C, cuComplex, unmqr)
GC2CL_REF_SOLVER(Z, cuDoubleComplex, unmqr)
#undef GC2CL_REF_SOLVER

#endif  // GC2CL_REFERENCE_CUSOLVER_DN_H
