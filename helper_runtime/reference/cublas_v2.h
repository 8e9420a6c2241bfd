// cublas_v2.h for the CPU reference: the cuBLAS subset helper_runtime/include/cublas_v2.h translates
// (level 1, gemv, ger, gemm, trsm in S/D/C/Z), as plain loops over host memory in the reference
// BLAS's order of operations: column-major, cublasOperation_t, negative increments walking from
// the end, beta == 0 never reading C (or y) and alpha == 0 never reading A and B. Both pointer modes
// read and write the same memory here, since device memory is host memory.
#ifndef GC2CL_REFERENCE_CUBLAS_V2_H
#define GC2CL_REFERENCE_CUBLAS_V2_H
#define GC2CL_CUBLAS_V2_H  // helper_runtime/include's translated cublas_v2.h must not follow

#include <cmath>
#include <type_traits>

#include "cuComplex.h"
#include "cublas_api.h"
#include "cuda_reference.h"

struct cublasContext {
  cublasPointerMode_t pointer_mode = CUBLAS_POINTER_MODE_HOST;
};

namespace gc2cl_ref {
namespace blas {

// The arithmetic each element type needs, written out as cuComplex.h does (no std::complex, whose
// multiplication adds C99 Annex G's NaN recovery).
template <class T> struct Real { using type = T; };
template <> struct Real<cuComplex> { using type = float; };
template <> struct Real<cuDoubleComplex> { using type = double; };
template <class T> using real_t = typename Real<T>::type;
template <class T> constexpr bool is_complex = !std::is_same_v<T, real_t<T>>;

template <class T> T add(T a, T b) {
  if constexpr (is_complex<T>) return T{a.x + b.x, a.y + b.y};
  else return a + b;
}
template <class T> T mul(T a, T b) {
  if constexpr (is_complex<T>) return T{a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x};
  else return a * b;
}
template <class T> T sub(T a, T b) {
  if constexpr (is_complex<T>) return T{a.x - b.x, a.y - b.y};
  else return a - b;
}
template <class T> T div(T a, T b) {
  if constexpr (is_complex<T>) {
    const real_t<T> d = b.x * b.x + b.y * b.y;
    return T{(a.x * b.x + a.y * b.y) / d, (a.y * b.x - a.x * b.y) / d};
  } else {
    return a / b;
  }
}
template <class T> T conj(T a) {
  if constexpr (is_complex<T>) return T{a.x, -a.y};
  else return a;
}
template <class T> bool is_zero(T a) {
  if constexpr (is_complex<T>) return a.x == 0 && a.y == 0;
  else return a == 0;
}
template <class T> bool is_one(T a) {
  if constexpr (is_complex<T>) return a.x == 1 && a.y == 0;
  else return a == 1;
}
// |re| + |im|: what i?amax, i?amin and ?asum measure.
template <class T> real_t<T> abs1(T a) {
  if constexpr (is_complex<T>) return std::fabs(a.x) + std::fabs(a.y);
  else return std::fabs(a);
}

// Element i of an n-element vector with increment inc (BLAS: a negative one starts at the end).
template <class T> T& at(T* x, int n, int inc, int i) {
  const long long start = inc >= 0 ? 0 : static_cast<long long>(n - 1) * -inc;
  return x[start + static_cast<long long>(i) * inc];
}
inline long long vector_elems(int n, int inc) { return n <= 0 ? 0 : 1 + static_cast<long long>(n - 1) * (inc < 0 ? -inc : inc); }
inline long long matrix_elems(int rows, int cols, int ld) {
  return rows <= 0 || cols <= 0 ? 0 : static_cast<long long>(cols - 1) * ld + rows;
}

// Operands lie in device memory, as on CUDA (where anything else is an illegal address).
template <class T> bool on_device(const T* p, long long elems) {
  return elems == 0 || device_range_ok(p, static_cast<std::size_t>(elems) * sizeof(T));
}

inline bool valid(cublasOperation_t op) { return op == CUBLAS_OP_N || op == CUBLAS_OP_T || op == CUBLAS_OP_C; }
// op(A)(i, j) of a column-major A.
template <class T> T op_at(const T* a, int lda, cublasOperation_t op, int i, int j) {
  if (op == CUBLAS_OP_N) return a[i + static_cast<long long>(j) * lda];
  const T v = a[j + static_cast<long long>(i) * lda];
  return op == CUBLAS_OP_C ? conj(v) : v;
}

template <class T> cublasStatus_t axpy(cublasHandle_t h, int n, const T* alpha, const T* x, int incx, T* y, int incy) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (n <= 0) return CUBLAS_STATUS_SUCCESS;
  if (!on_device(x, vector_elems(n, incx)) || !on_device(y, vector_elems(n, incy))) return CUBLAS_STATUS_EXECUTION_FAILED;
  for (int i = 0; i < n; ++i) at(y, n, incy, i) = add(at(y, n, incy, i), mul(*alpha, at(x, n, incx, i)));
  return CUBLAS_STATUS_SUCCESS;
}
template <class T> cublasStatus_t copy(cublasHandle_t h, int n, const T* x, int incx, T* y, int incy) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (n <= 0) return CUBLAS_STATUS_SUCCESS;
  if (!on_device(x, vector_elems(n, incx)) || !on_device(y, vector_elems(n, incy))) return CUBLAS_STATUS_EXECUTION_FAILED;
  for (int i = 0; i < n; ++i) at(y, n, incy, i) = at(x, n, incx, i);
  return CUBLAS_STATUS_SUCCESS;
}
template <class T> cublasStatus_t swap(cublasHandle_t h, int n, T* x, int incx, T* y, int incy) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (n <= 0) return CUBLAS_STATUS_SUCCESS;
  if (!on_device(x, vector_elems(n, incx)) || !on_device(y, vector_elems(n, incy))) return CUBLAS_STATUS_EXECUTION_FAILED;
  for (int i = 0; i < n; ++i) {
    const T t = at(x, n, incx, i);
    at(x, n, incx, i) = at(y, n, incy, i);
    at(y, n, incy, i) = t;
  }
  return CUBLAS_STATUS_SUCCESS;
}
// Like the reference BLAS, scal, nrm2, asum and i?amax do nothing for incx <= 0.
template <class T> cublasStatus_t scal(cublasHandle_t h, int n, const T* alpha, T* x, int incx) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (n <= 0 || incx <= 0) return CUBLAS_STATUS_SUCCESS;
  if (!on_device(x, vector_elems(n, incx))) return CUBLAS_STATUS_EXECUTION_FAILED;
  for (int i = 0; i < n; ++i) at(x, n, incx, i) = mul(*alpha, at(x, n, incx, i));
  return CUBLAS_STATUS_SUCCESS;
}
template <class T> cublasStatus_t dot(cublasHandle_t h, int n, const T* x, int incx, const T* y, int incy, T* result,
                                      bool conjugate) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (result == nullptr) return CUBLAS_STATUS_INVALID_VALUE;
  T sum{};
  if (n > 0) {
    if (!on_device(x, vector_elems(n, incx)) || !on_device(y, vector_elems(n, incy))) return CUBLAS_STATUS_EXECUTION_FAILED;
    for (int i = 0; i < n; ++i) {
      const T xi = at(x, n, incx, i);
      sum = add(sum, mul(conjugate ? conj(xi) : xi, at(y, n, incy, i)));
    }
  }
  *result = sum;
  return CUBLAS_STATUS_SUCCESS;
}
// The reference BLAS's scaled sum of squares, so huge elements do not overflow the norm.
template <class T> cublasStatus_t nrm2(cublasHandle_t h, int n, const T* x, int incx, real_t<T>* result) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (result == nullptr) return CUBLAS_STATUS_INVALID_VALUE;
  using R = real_t<T>;
  R scale = 0, ssq = 1;
  if (n > 0 && incx > 0) {
    if (!on_device(x, vector_elems(n, incx))) return CUBLAS_STATUS_EXECUTION_FAILED;
    auto add_part = [&](R v) {
      if (v == 0) return;
      const R a = std::fabs(v);
      if (scale < a) {
        ssq = 1 + ssq * (scale / a) * (scale / a);
        scale = a;
      } else {
        ssq += (a / scale) * (a / scale);
      }
    };
    for (int i = 0; i < n; ++i) {
      const T v = at(x, n, incx, i);
      if constexpr (is_complex<T>) {
        add_part(v.x);
        add_part(v.y);
      } else {
        add_part(v);
      }
    }
  }
  *result = scale * std::sqrt(ssq);
  return CUBLAS_STATUS_SUCCESS;
}
template <class T> cublasStatus_t asum(cublasHandle_t h, int n, const T* x, int incx, real_t<T>* result) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (result == nullptr) return CUBLAS_STATUS_INVALID_VALUE;
  real_t<T> sum = 0;
  if (n > 0 && incx > 0) {
    if (!on_device(x, vector_elems(n, incx))) return CUBLAS_STATUS_EXECUTION_FAILED;
    for (int i = 0; i < n; ++i) sum += abs1(at(x, n, incx, i));
  }
  *result = sum;
  return CUBLAS_STATUS_SUCCESS;
}
// The 1-based index of the first largest (or smallest) |re| + |im|; 0 for n <= 0 or incx <= 0.
template <class T> cublasStatus_t iamax(cublasHandle_t h, int n, const T* x, int incx, int* result, bool largest) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (result == nullptr) return CUBLAS_STATUS_INVALID_VALUE;
  int best = 0;
  if (n > 0 && incx > 0) {
    if (!on_device(x, vector_elems(n, incx))) return CUBLAS_STATUS_EXECUTION_FAILED;
    real_t<T> best_value = abs1(at(x, n, incx, 0));
    for (int i = 1; i < n; ++i) {
      const real_t<T> v = abs1(at(x, n, incx, i));
      if (largest ? v > best_value : v < best_value) {
        best_value = v;
        best = i;
      }
    }
    best += 1;
  }
  *result = best;
  return CUBLAS_STATUS_SUCCESS;
}

// y = alpha op(A) x + beta y, A m x n.
template <class T> cublasStatus_t gemv(cublasHandle_t h, cublasOperation_t trans, int m, int n, const T* alpha,
                                       const T* A, int lda, const T* x, int incx, const T* beta, T* y, int incy) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (!valid(trans) || m < 0 || n < 0 || lda < (m > 1 ? m : 1) || incx == 0 || incy == 0)
    return CUBLAS_STATUS_INVALID_VALUE;
  if (m == 0 || n == 0) return CUBLAS_STATUS_SUCCESS;
  const int rows = trans == CUBLAS_OP_N ? m : n, cols = trans == CUBLAS_OP_N ? n : m;
  if (!on_device(A, matrix_elems(m, n, lda)) || !on_device(x, vector_elems(cols, incx)) ||
      !on_device(y, vector_elems(rows, incy)))
    return CUBLAS_STATUS_EXECUTION_FAILED;
  for (int i = 0; i < rows; ++i) {
    T sum{};
    if (!is_zero(*alpha)) {
      for (int j = 0; j < cols; ++j) sum = add(sum, mul(op_at(A, lda, trans, i, j), at(x, cols, incx, j)));
      sum = mul(*alpha, sum);
    }
    T& yi = at(y, rows, incy, i);
    yi = is_zero(*beta) ? sum : add(sum, mul(*beta, yi));
  }
  return CUBLAS_STATUS_SUCCESS;
}

// A += alpha x y^T (or y^H).
template <class T> cublasStatus_t ger(cublasHandle_t h, int m, int n, const T* alpha, const T* x, int incx, const T* y,
                                      int incy, T* A, int lda, bool conjugate) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (m < 0 || n < 0 || lda < (m > 1 ? m : 1) || incx == 0 || incy == 0) return CUBLAS_STATUS_INVALID_VALUE;
  if (m == 0 || n == 0 || is_zero(*alpha)) return CUBLAS_STATUS_SUCCESS;
  if (!on_device(A, matrix_elems(m, n, lda)) || !on_device(x, vector_elems(m, incx)) || !on_device(y, vector_elems(n, incy)))
    return CUBLAS_STATUS_EXECUTION_FAILED;
  for (int j = 0; j < n; ++j) {
    const T yj = at(y, n, incy, j);
    const T t = mul(*alpha, conjugate ? conj(yj) : yj);
    for (int i = 0; i < m; ++i) {
      T& a = A[i + static_cast<long long>(j) * lda];
      a = add(a, mul(at(x, m, incx, i), t));
    }
  }
  return CUBLAS_STATUS_SUCCESS;
}

// C = alpha op(A) op(B) + beta C, C m x n, inner dimension k.
template <class T> cublasStatus_t gemm(cublasHandle_t h, cublasOperation_t ta, cublasOperation_t tb, int m, int n,
                                       int k, const T* alpha, const T* A, int lda, const T* B, int ldb, const T* beta,
                                       T* C, int ldc) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  const int a_rows = ta == CUBLAS_OP_N ? m : k, b_rows = tb == CUBLAS_OP_N ? k : n;
  if (!valid(ta) || !valid(tb) || m < 0 || n < 0 || k < 0 || lda < (a_rows > 1 ? a_rows : 1) ||
      ldb < (b_rows > 1 ? b_rows : 1) || ldc < (m > 1 ? m : 1))
    return CUBLAS_STATUS_INVALID_VALUE;
  if (m == 0 || n == 0) return CUBLAS_STATUS_SUCCESS;
  const bool product = !is_zero(*alpha) && k > 0;
  if ((product && (!on_device(A, matrix_elems(a_rows, ta == CUBLAS_OP_N ? k : m, lda)) ||
                   !on_device(B, matrix_elems(b_rows, tb == CUBLAS_OP_N ? n : k, ldb)))) ||
      !on_device(C, matrix_elems(m, n, ldc)))
    return CUBLAS_STATUS_EXECUTION_FAILED;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) {
      T sum{};
      if (product) {
        for (int l = 0; l < k; ++l) sum = add(sum, mul(op_at(A, lda, ta, i, l), op_at(B, ldb, tb, l, j)));
        sum = mul(*alpha, sum);
      }
      T& c = C[i + static_cast<long long>(j) * ldc];
      c = is_zero(*beta) ? sum : add(sum, mul(*beta, c));
    }
  }
  return CUBLAS_STATUS_SUCCESS;
}

// Solves op(A) X = alpha B (left) or X op(A) = alpha B (right) for X, which overwrites B; A is
// triangular (uplo), its diagonal taken as ones for CUBLAS_DIAG_UNIT.
template <class T> cublasStatus_t trsm(cublasHandle_t h, cublasSideMode_t side, cublasFillMode_t uplo,
                                       cublasOperation_t trans, cublasDiagType_t diag, int m, int n, const T* alpha,
                                       const T* A, int lda, T* B, int ldb) {
  if (h == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  const bool left = side == CUBLAS_SIDE_LEFT;
  const int order = left ? m : n;
  if ((side != CUBLAS_SIDE_LEFT && side != CUBLAS_SIDE_RIGHT) ||
      (uplo != CUBLAS_FILL_MODE_LOWER && uplo != CUBLAS_FILL_MODE_UPPER) || !valid(trans) ||
      (diag != CUBLAS_DIAG_UNIT && diag != CUBLAS_DIAG_NON_UNIT) || m < 0 || n < 0 ||
      lda < (order > 1 ? order : 1) || ldb < (m > 1 ? m : 1))
    return CUBLAS_STATUS_INVALID_VALUE;
  if (m == 0 || n == 0) return CUBLAS_STATUS_SUCCESS;
  if (!on_device(A, matrix_elems(order, order, lda)) || !on_device(B, matrix_elems(m, n, ldb)))
    return CUBLAS_STATUS_EXECUTION_FAILED;
  // M = op(A) (left) or op(A)^T (right: X op(A) = alpha B is op(A)^T X^T = alpha B^T), so every
  // case solves M x = alpha b for each column (left) or row (right) b of B. Each of "op
  // transposes" and "right side" turns the triangle over once.
  const bool op_transposes = trans != CUBLAS_OP_N;
  const bool m_lower = ((uplo == CUBLAS_FILL_MODE_LOWER) != op_transposes) != !left;
  auto m_at = [&](int i, int j) { return left ? op_at(A, lda, trans, i, j) : op_at(A, lda, trans, j, i); };
  const int count = left ? n : m;
  for (int v = 0; v < count; ++v) {
    auto b = [&](int i) -> T& {
      return left ? B[i + static_cast<long long>(v) * ldb] : B[v + static_cast<long long>(i) * ldb];
    };
    for (int i = 0; i < order; ++i) b(i) = mul(*alpha, b(i));
    for (int s = 0; s < order; ++s) {
      const int i = m_lower ? s : order - 1 - s;
      T sum = b(i);
      for (int t = 0; t < s; ++t) {
        const int j = m_lower ? t : order - 1 - t;
        sum = sub(sum, mul(m_at(i, j), b(j)));
      }
      b(i) = diag == CUBLAS_DIAG_UNIT ? sum : div(sum, m_at(i, i));
    }
  }
  return CUBLAS_STATUS_SUCCESS;
}

}  // namespace blas
}  // namespace gc2cl_ref

inline cublasStatus_t cublasCreate(cublasHandle_t* handle) {
  if (handle == nullptr) return CUBLAS_STATUS_INVALID_VALUE;
  *handle = new cublasContext();
  return CUBLAS_STATUS_SUCCESS;
}
inline cublasStatus_t cublasDestroy(cublasHandle_t handle) {
  if (handle == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  delete handle;
  return CUBLAS_STATUS_SUCCESS;
}
inline cublasStatus_t cublasSetPointerMode(cublasHandle_t handle, cublasPointerMode_t mode) {
  if (handle == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (mode != CUBLAS_POINTER_MODE_HOST && mode != CUBLAS_POINTER_MODE_DEVICE) return CUBLAS_STATUS_INVALID_VALUE;
  handle->pointer_mode = mode;
  return CUBLAS_STATUS_SUCCESS;
}
inline cublasStatus_t cublasGetPointerMode(cublasHandle_t handle, cublasPointerMode_t* mode) {
  if (handle == nullptr) return CUBLAS_STATUS_NOT_INITIALIZED;
  if (mode == nullptr) return CUBLAS_STATUS_INVALID_VALUE;
  *mode = handle->pointer_mode;
  return CUBLAS_STATUS_SUCCESS;
}
inline const char* cublasGetStatusName(cublasStatus_t status) {
  switch (status) {
    case CUBLAS_STATUS_SUCCESS: return "CUBLAS_STATUS_SUCCESS";
    case CUBLAS_STATUS_NOT_INITIALIZED: return "CUBLAS_STATUS_NOT_INITIALIZED";
    case CUBLAS_STATUS_ALLOC_FAILED: return "CUBLAS_STATUS_ALLOC_FAILED";
    case CUBLAS_STATUS_INVALID_VALUE: return "CUBLAS_STATUS_INVALID_VALUE";
    case CUBLAS_STATUS_ARCH_MISMATCH: return "CUBLAS_STATUS_ARCH_MISMATCH";
    case CUBLAS_STATUS_MAPPING_ERROR: return "CUBLAS_STATUS_MAPPING_ERROR";
    case CUBLAS_STATUS_EXECUTION_FAILED: return "CUBLAS_STATUS_EXECUTION_FAILED";
    case CUBLAS_STATUS_INTERNAL_ERROR: return "CUBLAS_STATUS_INTERNAL_ERROR";
    case CUBLAS_STATUS_NOT_SUPPORTED: return "CUBLAS_STATUS_NOT_SUPPORTED";
    case CUBLAS_STATUS_LICENSE_ERROR: return "CUBLAS_STATUS_LICENSE_ERROR";
  }
  return "CUBLAS_STATUS_UNKNOWN";
}
inline const char* cublasGetStatusString(cublasStatus_t status) { return cublasGetStatusName(status); }
inline void cublasGetErrorName(cublasStatus_t status, const char** name) {
  if (name != nullptr) *name = cublasGetStatusName(status);
}
inline void cublasGetErrorString(cublasStatus_t status, const char** text) {
  if (text != nullptr) *text = cublasGetStatusString(status);
}

#define GC2CL_REF_BLAS(P, p, T, R, U, C)                                                                       \
  inline cublasStatus_t cublas##P##axpy(cublasHandle_t h, int n, const T* alpha, const T* x, int incx, T* y,   \
                                        int incy) {                                                            \
    return gc2cl_ref::blas::axpy(h, n, alpha, x, incx, y, incy);                                                \
  }                                                                                                            \
  inline cublasStatus_t cublas##P##copy(cublasHandle_t h, int n, const T* x, int incx, T* y, int incy) {       \
    return gc2cl_ref::blas::copy(h, n, x, incx, y, incy);                                                       \
  }                                                                                                            \
  inline cublasStatus_t cublas##P##swap(cublasHandle_t h, int n, T* x, int incx, T* y, int incy) {             \
    return gc2cl_ref::blas::swap(h, n, x, incx, y, incy);                                                       \
  }                                                                                                            \
  inline cublasStatus_t cublas##P##scal(cublasHandle_t h, int n, const T* alpha, T* x, int incx) {             \
    return gc2cl_ref::blas::scal(h, n, alpha, x, incx);                                                         \
  }                                                                                                            \
  inline cublasStatus_t cublasI##p##amax(cublasHandle_t h, int n, const T* x, int incx, int* result) {         \
    return gc2cl_ref::blas::iamax(h, n, x, incx, result, true);                                                 \
  }                                                                                                            \
  inline cublasStatus_t cublasI##p##amin(cublasHandle_t h, int n, const T* x, int incx, int* result) {         \
    return gc2cl_ref::blas::iamax(h, n, x, incx, result, false);                                                \
  }                                                                                                            \
  inline cublasStatus_t cublas##R##nrm2(cublasHandle_t h, int n, const T* x, int incx,                         \
                                        gc2cl_ref::blas::real_t<T>* result) {                                  \
    return gc2cl_ref::blas::nrm2(h, n, x, incx, result);                                                        \
  }                                                                                                            \
  inline cublasStatus_t cublas##R##asum(cublasHandle_t h, int n, const T* x, int incx,                         \
                                        gc2cl_ref::blas::real_t<T>* result) {                                  \
    return gc2cl_ref::blas::asum(h, n, x, incx, result);                                                        \
  }                                                                                                            \
  inline cublasStatus_t cublas##P##U(cublasHandle_t h, int n, const T* x, int incx, const T* y, int incy,      \
                                     T* result) {                                                              \
    return gc2cl_ref::blas::dot(h, n, x, incx, y, incy, result, false);                                         \
  }                                                                                                            \
  inline cublasStatus_t cublas##P##gemv(cublasHandle_t h, cublasOperation_t trans, int m, int n,               \
                                        const T* alpha, const T* A, int lda, const T* x, int incx,             \
                                        const T* beta, T* y, int incy) {                                       \
    return gc2cl_ref::blas::gemv(h, trans, m, n, alpha, A, lda, x, incx, beta, y, incy);                        \
  }                                                                                                            \
  inline cublasStatus_t cublas##P##gemm(cublasHandle_t h, cublasOperation_t ta, cublasOperation_t tb, int m,   \
                                        int n, int k, const T* alpha, const T* A, int lda, const T* B,         \
                                        int ldb, const T* beta, T* C, int ldc) {                               \
    return gc2cl_ref::blas::gemm(h, ta, tb, m, n, k, alpha, A, lda, B, ldb, beta, C, ldc);                      \
  }                                                                                                            \
  inline cublasStatus_t cublas##P##trsm(cublasHandle_t h, cublasSideMode_t side, cublasFillMode_t uplo,        \
                                        cublasOperation_t trans, cublasDiagType_t diag, int m, int n,          \
                                        const T* alpha, const T* A, int lda, T* B, int ldb) {                  \
    return gc2cl_ref::blas::trsm(h, side, uplo, trans, diag, m, n, alpha, A, lda, B, ldb);                      \
  }                                                                                                            \
  inline cublasStatus_t cublas##P##C(cublasHandle_t h, int m, int n, const T* alpha, const T* x, int incx,     \
                                     const T* y, int incy, T* A, int lda) {                                    \
    return gc2cl_ref::blas::ger(h, m, n, alpha, x, incx, y, incy, A, lda, false);                               \
  }
// P: the routine prefix; p: i?amax's; R: nrm2/asum's (Sc, Dz for complex); U: the unconjugated dot;
// C: the unconjugated rank-1 update.
GC2CL_REF_BLAS(S, s, float, S, dot, ger)
GC2CL_REF_BLAS(D, d, double, D, dot, ger)
GC2CL_REF_BLAS(C, c, cuComplex, Sc, dotu, geru)
GC2CL_REF_BLAS(Z, z, cuDoubleComplex, Dz, dotu, geru)
#undef GC2CL_REF_BLAS

// The conjugated forms, complex only.
inline cublasStatus_t cublasCdotc(cublasHandle_t h, int n, const cuComplex* x, int incx, const cuComplex* y, int incy,
                                  cuComplex* result) {
  return gc2cl_ref::blas::dot(h, n, x, incx, y, incy, result, true);
}
inline cublasStatus_t cublasZdotc(cublasHandle_t h, int n, const cuDoubleComplex* x, int incx,
                                  const cuDoubleComplex* y, int incy, cuDoubleComplex* result) {
  return gc2cl_ref::blas::dot(h, n, x, incx, y, incy, result, true);
}
inline cublasStatus_t cublasCgerc(cublasHandle_t h, int m, int n, const cuComplex* alpha, const cuComplex* x, int incx,
                                  const cuComplex* y, int incy, cuComplex* A, int lda) {
  return gc2cl_ref::blas::ger(h, m, n, alpha, x, incx, y, incy, A, lda, true);
}
inline cublasStatus_t cublasZgerc(cublasHandle_t h, int m, int n, const cuDoubleComplex* alpha,
                                  const cuDoubleComplex* x, int incx, const cuDoubleComplex* y, int incy,
                                  cuDoubleComplex* A, int lda) {
  return gc2cl_ref::blas::ger(h, m, n, alpha, x, incx, y, incy, A, lda, true);
}

#endif  // GC2CL_REFERENCE_CUBLAS_V2_H
