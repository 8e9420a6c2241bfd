// cuBLAS level 2 and 3 (gemv, ger, gemm, trsm) over CLBlast, column-major.
#include <type_traits>

#include "blas_call.h"

namespace gc2cl {
namespace blas {
namespace {

constexpr clblast::Layout k_col = clblast::Layout::kColMajor;

template <class T> cublasStatus_t gemv(cublasHandle_t h, cublasOperation_t trans, int m, int n, const T* alpha,
                                       const T* A, int lda, const T* x, int incx, const T* beta, T* y, int incy) {
  BlasCall call(h, "cublas?gemv");
  if (!call.ok()) return call.status();
  if (!valid(trans) || m < 0 || n < 0) return call.reject(CUBLAS_STATUS_INVALID_VALUE, "bad trans, m or n");
  if (m == 0 || n == 0) return call.status();
  const int x_len = trans == CUBLAS_OP_N ? n : m;
  const int y_len = trans == CUBLAS_OP_N ? m : n;
  cl_t<T> a, b;
  Operand ma, vx, vy;
  if (call.scalar(alpha, "alpha", &a) && call.scalar(beta, "beta", &b) &&
      call.matrix(A, m, n, lda, sizeof(T), "A", &ma) && call.vector(x, x_len, incx, sizeof(T), "x", &vx) &&
      call.vector(y, y_len, incy, sizeof(T), "y", &vy))
    call.check(clblast::Gemv<cl_t<T>>(k_col, transpose(trans), m, n, a, ma.buffer, ma.offset, lda, vx.buffer,
                                      vx.offset, incx, b, vy.buffer, vy.offset, incy, call.queue()));
  return call.status();
}

enum class Conjugate { no, yes };

template <class T> cublasStatus_t ger(cublasHandle_t h, int m, int n, const T* alpha, const T* x, int incx,
                                      const T* y, int incy, T* A, int lda, Conjugate conj) {
  BlasCall call(h, "cublas?ger");
  if (!call.ok()) return call.status();
  if (m < 0 || n < 0) return call.reject(CUBLAS_STATUS_INVALID_VALUE, "negative m or n");
  if (m == 0 || n == 0) return call.status();
  cl_t<T> a;
  Operand vx, vy, ma;
  if (!call.scalar(alpha, "alpha", &a) || !call.vector(x, m, incx, sizeof(T), "x", &vx) ||
      !call.vector(y, n, incy, sizeof(T), "y", &vy) || !call.matrix(A, m, n, lda, sizeof(T), "A", &ma))
    return call.status();
  clblast::StatusCode code;
  if constexpr (std::is_same_v<T, cl_t<T>>) {
    code = clblast::Ger<T>(k_col, m, n, a, vx.buffer, vx.offset, incx, vy.buffer, vy.offset, incy, ma.buffer,
                           ma.offset, lda, call.queue());
  } else if (conj == Conjugate::yes) {
    code = clblast::Gerc<cl_t<T>>(k_col, m, n, a, vx.buffer, vx.offset, incx, vy.buffer, vy.offset, incy, ma.buffer,
                                  ma.offset, lda, call.queue());
  } else {
    code = clblast::Geru<cl_t<T>>(k_col, m, n, a, vx.buffer, vx.offset, incx, vy.buffer, vy.offset, incy, ma.buffer,
                                  ma.offset, lda, call.queue());
  }
  call.check(code);
  return call.status();
}

template <class T> cublasStatus_t gemm(cublasHandle_t h, cublasOperation_t ta, cublasOperation_t tb, int m, int n,
                                       int k, const T* alpha, const T* A, int lda, const T* B, int ldb,
                                       const T* beta, T* C, int ldc) {
  BlasCall call(h, "cublas?gemm");
  if (!call.ok()) return call.status();
  if (!valid(ta) || !valid(tb) || m < 0 || n < 0 || k < 0)
    return call.reject(CUBLAS_STATUS_INVALID_VALUE, "bad transa, transb, m, n or k");
  if (m == 0 || n == 0) return call.status();
  cl_t<T> a, b;
  Operand mc;
  if (!call.scalar(alpha, "alpha", &a) || !call.scalar(beta, "beta", &b) ||
      !call.matrix(C, m, n, ldc, sizeof(T), "C", &mc))
    return call.status();
  if (k == 0) {
    // C = beta * C; CLBlast rejects k = 0. Column by column, as C's columns need not be contiguous.
    if (b == cl_t<T>(1)) return call.status();
    for (int j = 0; j < n && call.ok(); ++j)
      call.check(clblast::Scal<cl_t<T>>(m, b, mc.buffer, mc.offset + static_cast<size_t>(j) * ldc, 1, call.queue()));
    return call.status();
  }
  Operand ma, mb;
  const bool a_n = ta == CUBLAS_OP_N, b_n = tb == CUBLAS_OP_N;
  if (call.matrix(A, a_n ? m : k, a_n ? k : m, lda, sizeof(T), "A", &ma) &&
      call.matrix(B, b_n ? k : n, b_n ? n : k, ldb, sizeof(T), "B", &mb))
    call.check(clblast::Gemm<cl_t<T>>(k_col, transpose(ta), transpose(tb), m, n, k, a, ma.buffer, ma.offset, lda,
                                      mb.buffer, mb.offset, ldb, b, mc.buffer, mc.offset, ldc, call.queue()));
  return call.status();
}

template <class T> cublasStatus_t trsm(cublasHandle_t h, cublasSideMode_t s, cublasFillMode_t uplo,
                                       cublasOperation_t trans, cublasDiagType_t diag, int m, int n, const T* alpha,
                                       const T* A, int lda, T* B, int ldb) {
  BlasCall call(h, "cublas?trsm");
  if (!call.ok()) return call.status();
  if (!valid(trans) || m < 0 || n < 0) return call.reject(CUBLAS_STATUS_INVALID_VALUE, "bad trans, m or n");
  if (m == 0 || n == 0) return call.status();
  const int order = s == CUBLAS_SIDE_LEFT ? m : n;
  cl_t<T> a;
  Operand ma, mb;
  if (call.scalar(alpha, "alpha", &a) && call.matrix(A, order, order, lda, sizeof(T), "A", &ma) &&
      call.matrix(B, m, n, ldb, sizeof(T), "B", &mb))
    call.check(clblast::Trsm<cl_t<T>>(k_col, side(s), triangle(uplo), transpose(trans), diagonal(diag), m, n, a,
                                      ma.buffer, ma.offset, lda, mb.buffer, mb.offset, ldb, call.queue()));
  return call.status();
}

}  // namespace
}  // namespace blas
}  // namespace gc2cl

using namespace gc2cl::blas;

#define GC2CL_BLAS_L23(P, T)                                                                              \
  cublasStatus_t cublas##P##gemv(cublasHandle_t h, cublasOperation_t trans, int m, int n, const T* alpha, \
                                 const T* A, int lda, const T* x, int incx, const T* beta, T* y,         \
                                 int incy) {                                                            \
    return gemv(h, trans, m, n, alpha, A, lda, x, incx, beta, y, incy);                                 \
  }                                                                                                     \
  cublasStatus_t cublas##P##gemm(cublasHandle_t h, cublasOperation_t transa, cublasOperation_t transb,    \
                                 int m, int n, int k, const T* alpha, const T* A, int lda, const T* B,   \
                                 int ldb, const T* beta, T* C, int ldc) {                                \
    return gemm(h, transa, transb, m, n, k, alpha, A, lda, B, ldb, beta, C, ldc);                       \
  }                                                                                                     \
  cublasStatus_t cublas##P##trsm(cublasHandle_t h, cublasSideMode_t side, cublasFillMode_t uplo,          \
                                 cublasOperation_t trans, cublasDiagType_t diag, int m, int n,           \
                                 const T* alpha, const T* A, int lda, T* B, int ldb) {                   \
    return trsm(h, side, uplo, trans, diag, m, n, alpha, A, lda, B, ldb);                               \
  }
GC2CL_BLAS_L23(S, float)
GC2CL_BLAS_L23(D, double)
GC2CL_BLAS_L23(C, cuComplex)
GC2CL_BLAS_L23(Z, cuDoubleComplex)
#undef GC2CL_BLAS_L23

cublasStatus_t cublasSger(cublasHandle_t h, int m, int n, const float* alpha, const float* x, int incx,
                          const float* y, int incy, float* A, int lda) {
  return ger(h, m, n, alpha, x, incx, y, incy, A, lda, Conjugate::no);
}
cublasStatus_t cublasDger(cublasHandle_t h, int m, int n, const double* alpha, const double* x, int incx,
                          const double* y, int incy, double* A, int lda) {
  return ger(h, m, n, alpha, x, incx, y, incy, A, lda, Conjugate::no);
}
cublasStatus_t cublasCgeru(cublasHandle_t h, int m, int n, const cuComplex* alpha, const cuComplex* x, int incx,
                           const cuComplex* y, int incy, cuComplex* A, int lda) {
  return ger(h, m, n, alpha, x, incx, y, incy, A, lda, Conjugate::no);
}
cublasStatus_t cublasCgerc(cublasHandle_t h, int m, int n, const cuComplex* alpha, const cuComplex* x, int incx,
                           const cuComplex* y, int incy, cuComplex* A, int lda) {
  return ger(h, m, n, alpha, x, incx, y, incy, A, lda, Conjugate::yes);
}
cublasStatus_t cublasZgeru(cublasHandle_t h, int m, int n, const cuDoubleComplex* alpha, const cuDoubleComplex* x,
                           int incx, const cuDoubleComplex* y, int incy, cuDoubleComplex* A, int lda) {
  return ger(h, m, n, alpha, x, incx, y, incy, A, lda, Conjugate::no);
}
cublasStatus_t cublasZgerc(cublasHandle_t h, int m, int n, const cuDoubleComplex* alpha, const cuDoubleComplex* x,
                           int incx, const cuDoubleComplex* y, int incy, cuDoubleComplex* A, int lda) {
  return ger(h, m, n, alpha, x, incx, y, incy, A, lda, Conjugate::yes);
}
