// The host DenseSolverBackend: each call, under the runtime's lock, reads its operands from device
// memory through the stream (so every command enqueued before has completed), runs LAPACKE on
// them, and writes the results and devInfo back through the stream, in order.
// LAPACKE's complex arguments as std::complex (same layout as cuComplex).
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <complex>

#include <lapacke.h>

#include <string>
#include <vector>

#include "library_bridge.h"
#include "solver_backend.h"

namespace gc2cl {
namespace solver {
namespace {

// Elements a rows x cols column-major matrix with leading dimension ld spans.
size_t extent(int rows, int cols, int ld) {
  return rows > 0 && cols > 0 ? (static_cast<size_t>(cols) - 1) * ld + rows : 0;
}

// One device operand copied to the host for the duration of a call.
template <class T> struct HostCopy {
  DeviceRange range;
  std::vector<T> data;
};

class Transfer {
 public:
  bool ok() const { return m_ok; }
  cusolverStatus_t status() const { return m_status; }
  template <class T> bool in(const void* p, size_t count, const char* what, HostCopy<T>* out) {
    out->data.assign(count > 0 ? count : 1, T{});
    if (count == 0) return true;
    if (!m_call.resolve(p, count * sizeof(T), what, &out->range)) return fail(CUSOLVER_STATUS_INVALID_VALUE);
    if (!m_call.read(out->range, out->data.data(), count * sizeof(T))) return fail(CUSOLVER_STATUS_EXECUTION_FAILED);
    return true;
  }
  // Resolves without reading (an output only).
  template <class T> bool out_only(void* p, size_t count, const char* what, HostCopy<T>* out) {
    out->data.assign(count > 0 ? count : 1, T{});
    if (count == 0) return true;
    if (!m_call.resolve(p, count * sizeof(T), what, &out->range)) return fail(CUSOLVER_STATUS_INVALID_VALUE);
    return true;
  }
  template <class T> bool back(const HostCopy<T>& copy, size_t count) {
    if (count == 0) return true;
    if (!m_call.write(copy.range, copy.data.data(), count * sizeof(T))) return fail(CUSOLVER_STATUS_EXECUTION_FAILED);
    return true;
  }
  // devInfo from LAPACKE's return value.
  bool info(int* dev_info, lapack_int value) {
    HostCopy<int> copy;
    if (!out_only(dev_info, 1, "devInfo", &copy)) return false;
    copy.data[0] = static_cast<int>(value);
    return back(copy, 1);
  }

 private:
  bool fail(cusolverStatus_t status) {
    m_status = status;
    m_ok = false;
    return false;
  }
  LibraryCall m_call;
  bool m_ok = m_call.ok();
  cusolverStatus_t m_status = m_ok ? CUSOLVER_STATUS_SUCCESS : CUSOLVER_STATUS_NOT_INITIALIZED;
};

char trans_char(cublasOperation_t op) { return op == CUBLAS_OP_N ? 'N' : op == CUBLAS_OP_T ? 'T' : 'C'; }
char uplo_char(cublasFillMode_t uplo) { return uplo == CUBLAS_FILL_MODE_UPPER ? 'U' : 'L'; }
char side_char(cublasSideMode_t side) { return side == CUBLAS_SIDE_LEFT ? 'L' : 'R'; }

// LAPACKE in both precisions under one name.
lapack_int getrf(int m, int n, float* a, int lda, lapack_int* ipiv) { return LAPACKE_sgetrf(LAPACK_COL_MAJOR, m, n, a, lda, ipiv); }
lapack_int getrf(int m, int n, double* a, int lda, lapack_int* ipiv) { return LAPACKE_dgetrf(LAPACK_COL_MAJOR, m, n, a, lda, ipiv); }
lapack_int getrs(char t, int n, int nrhs, const float* a, int lda, const lapack_int* ipiv, float* b, int ldb) {
  return LAPACKE_sgetrs(LAPACK_COL_MAJOR, t, n, nrhs, a, lda, ipiv, b, ldb);
}
lapack_int getrs(char t, int n, int nrhs, const double* a, int lda, const lapack_int* ipiv, double* b, int ldb) {
  return LAPACKE_dgetrs(LAPACK_COL_MAJOR, t, n, nrhs, a, lda, ipiv, b, ldb);
}
lapack_int potrf(char u, int n, float* a, int lda) { return LAPACKE_spotrf(LAPACK_COL_MAJOR, u, n, a, lda); }
lapack_int potrf(char u, int n, double* a, int lda) { return LAPACKE_dpotrf(LAPACK_COL_MAJOR, u, n, a, lda); }
lapack_int potrs(char u, int n, int nrhs, const float* a, int lda, float* b, int ldb) {
  return LAPACKE_spotrs(LAPACK_COL_MAJOR, u, n, nrhs, a, lda, b, ldb);
}
lapack_int potrs(char u, int n, int nrhs, const double* a, int lda, double* b, int ldb) {
  return LAPACKE_dpotrs(LAPACK_COL_MAJOR, u, n, nrhs, a, lda, b, ldb);
}
lapack_int geqrf(int m, int n, float* a, int lda, float* tau) { return LAPACKE_sgeqrf(LAPACK_COL_MAJOR, m, n, a, lda, tau); }
lapack_int geqrf(int m, int n, double* a, int lda, double* tau) { return LAPACKE_dgeqrf(LAPACK_COL_MAJOR, m, n, a, lda, tau); }
// LAPACK calls real ormqr's conjugate transpose 'T'.
lapack_int ormqr(char s, char t, int m, int n, int k, const float* a, int lda, const float* tau, float* c, int ldc) {
  return LAPACKE_sormqr(LAPACK_COL_MAJOR, s, t == 'C' ? 'T' : t, m, n, k, a, lda, tau, c, ldc);
}
lapack_int ormqr(char s, char t, int m, int n, int k, const double* a, int lda, const double* tau, double* c, int ldc) {
  return LAPACKE_dormqr(LAPACK_COL_MAJOR, s, t == 'C' ? 'T' : t, m, n, k, a, lda, tau, c, ldc);
}

using cf = std::complex<float>;
using cd = std::complex<double>;
lapack_int getrf(int m, int n, cf* a, int lda, lapack_int* ipiv) { return LAPACKE_cgetrf(LAPACK_COL_MAJOR, m, n, a, lda, ipiv); }
lapack_int getrf(int m, int n, cd* a, int lda, lapack_int* ipiv) { return LAPACKE_zgetrf(LAPACK_COL_MAJOR, m, n, a, lda, ipiv); }
lapack_int getrs(char t, int n, int nrhs, const cf* a, int lda, const lapack_int* ipiv, cf* b, int ldb) {
  return LAPACKE_cgetrs(LAPACK_COL_MAJOR, t, n, nrhs, a, lda, ipiv, b, ldb);
}
lapack_int getrs(char t, int n, int nrhs, const cd* a, int lda, const lapack_int* ipiv, cd* b, int ldb) {
  return LAPACKE_zgetrs(LAPACK_COL_MAJOR, t, n, nrhs, a, lda, ipiv, b, ldb);
}
lapack_int potrf(char u, int n, cf* a, int lda) { return LAPACKE_cpotrf(LAPACK_COL_MAJOR, u, n, a, lda); }
lapack_int potrf(char u, int n, cd* a, int lda) { return LAPACKE_zpotrf(LAPACK_COL_MAJOR, u, n, a, lda); }
lapack_int potrs(char u, int n, int nrhs, const cf* a, int lda, cf* b, int ldb) {
  return LAPACKE_cpotrs(LAPACK_COL_MAJOR, u, n, nrhs, a, lda, b, ldb);
}
lapack_int potrs(char u, int n, int nrhs, const cd* a, int lda, cd* b, int ldb) {
  return LAPACKE_zpotrs(LAPACK_COL_MAJOR, u, n, nrhs, a, lda, b, ldb);
}
lapack_int geqrf(int m, int n, cf* a, int lda, cf* tau) { return LAPACKE_cgeqrf(LAPACK_COL_MAJOR, m, n, a, lda, tau); }
lapack_int geqrf(int m, int n, cd* a, int lda, cd* tau) { return LAPACKE_zgeqrf(LAPACK_COL_MAJOR, m, n, a, lda, tau); }
lapack_int ormqr(char s, char t, int m, int n, int k, const cf* a, int lda, const cf* tau, cf* c, int ldc) {
  return LAPACKE_cunmqr(LAPACK_COL_MAJOR, s, t, m, n, k, a, lda, tau, c, ldc);
}
lapack_int ormqr(char s, char t, int m, int n, int k, const cd* a, int lda, const cd* tau, cd* c, int ldc) {
  return LAPACKE_zunmqr(LAPACK_COL_MAJOR, s, t, m, n, k, a, lda, tau, c, ldc);
}

// The entry points checked every argument, so LAPACKE rejecting one is a bug here.
cusolverStatus_t rejected(const char* routine, lapack_int r) {
  set_library_error(std::string("LAPACKE ") + routine + " rejected argument " + std::to_string(-r));
  return CUSOLVER_STATUS_INTERNAL_ERROR;
}

static_assert(sizeof(lapack_int) == sizeof(int), "devIpiv is int: LAPACKE must use 32-bit integers");

template <class T> cusolverStatus_t do_getrf(int m, int n, void* A, int lda, int* ipiv, int* info) {
  Transfer t;
  HostCopy<T> a;
  HostCopy<int> piv;
  const size_t k = static_cast<size_t>(m < n ? m : n);
  if (!t.ok() || !t.in(A, extent(m, n, lda), "A", &a) || !t.out_only(ipiv, k, "devIpiv", &piv)) return t.status();
  const lapack_int r = getrf(m, n, a.data.data(), lda, piv.data.data());
  if (r < 0) return rejected("?getrf", r);
  if (t.back(a, extent(m, n, lda)) && t.back(piv, k)) t.info(info, r);
  return t.status();
}

template <class T> cusolverStatus_t do_getrs(cublasOperation_t trans, int n, int nrhs, const void* A, int lda,
                                             const int* ipiv, void* B, int ldb, int* info) {
  Transfer t;
  HostCopy<T> a, b;
  HostCopy<int> piv;
  if (!t.ok() || !t.in(A, extent(n, n, lda), "A", &a) || !t.in(ipiv, static_cast<size_t>(n), "devIpiv", &piv) ||
      !t.in(B, extent(n, nrhs, ldb), "B", &b))
    return t.status();
  const lapack_int r = getrs(trans_char(trans), n, nrhs, a.data.data(), lda, piv.data.data(), b.data.data(), ldb);
  if (r < 0) return rejected("?getrs", r);
  if (t.back(b, extent(n, nrhs, ldb))) t.info(info, r);
  return t.status();
}

template <class T> cusolverStatus_t do_potrf(cublasFillMode_t uplo, int n, void* A, int lda, int* info) {
  Transfer t;
  HostCopy<T> a;
  if (!t.ok() || !t.in(A, extent(n, n, lda), "A", &a)) return t.status();
  const lapack_int r = potrf(uplo_char(uplo), n, a.data.data(), lda);
  if (r < 0) return rejected("?potrf", r);
  if (t.back(a, extent(n, n, lda))) t.info(info, r);
  return t.status();
}

template <class T> cusolverStatus_t do_potrs(cublasFillMode_t uplo, int n, int nrhs, const void* A, int lda, void* B,
                                             int ldb, int* info) {
  Transfer t;
  HostCopy<T> a, b;
  if (!t.ok() || !t.in(A, extent(n, n, lda), "A", &a) || !t.in(B, extent(n, nrhs, ldb), "B", &b)) return t.status();
  const lapack_int r = potrs(uplo_char(uplo), n, nrhs, a.data.data(), lda, b.data.data(), ldb);
  if (r < 0) return rejected("?potrs", r);
  if (t.back(b, extent(n, nrhs, ldb))) t.info(info, r);
  return t.status();
}

template <class T> cusolverStatus_t do_geqrf(int m, int n, void* A, int lda, void* tau, int* info) {
  Transfer t;
  HostCopy<T> a, tu;
  const size_t k = static_cast<size_t>(m < n ? m : n);
  if (!t.ok() || !t.in(A, extent(m, n, lda), "A", &a) || !t.out_only(tau, k, "TAU", &tu)) return t.status();
  const lapack_int r = geqrf(m, n, a.data.data(), lda, tu.data.data());
  if (r < 0) return rejected("?geqrf", r);
  if (t.back(a, extent(m, n, lda)) && t.back(tu, k)) t.info(info, r);
  return t.status();
}

template <class T> cusolverStatus_t do_ormqr(cublasSideMode_t side, cublasOperation_t trans, int m, int n, int k,
                                             const void* A, int lda, const void* tau, void* C, int ldc, int* info) {
  Transfer t;
  HostCopy<T> a, tu, c;
  const int a_rows = side == CUBLAS_SIDE_LEFT ? m : n;
  if (!t.ok() || !t.in(A, extent(a_rows, k, lda), "A", &a) || !t.in(tau, static_cast<size_t>(k), "tau", &tu) ||
      !t.in(C, extent(m, n, ldc), "C", &c))
    return t.status();
  const lapack_int r = ormqr(side_char(side), trans_char(trans), m, n, k, a.data.data(), lda, tu.data.data(),
                             c.data.data(), ldc);
  if (r < 0) return rejected("?ormqr", r);
  if (t.back(c, extent(m, n, ldc))) t.info(info, r);
  return t.status();
}

// Calls f with a value of the element type `p` names.
// cuSOLVER factors a matrix holding NaN like any other; LAPACKE's high-level routines refuse it
// (a negative return naming the array, which rejected() would report as an internal error), so
// the check is switched off before every call.
template <class F> cusolverStatus_t dispatch(Precision p, F&& f) {
  LAPACKE_set_nancheck(0);
  switch (p) {
    case Precision::single: return f(float{});
    case Precision::double_: return f(double{});
    case Precision::complex_single: return f(cf{});
    case Precision::complex_double: return f(cd{});
  }
  return CUSOLVER_STATUS_INTERNAL_ERROR;
}

class LapackeBackend : public DenseSolverBackend {
 public:
  int workspace_elements(Routine, Precision, int, int) const override { return 1; }  // works on host copies
  cusolverStatus_t getrf(Precision p, int m, int n, void* A, int lda, int* ipiv, int* info) override {
    return dispatch(p, [&](auto t) { return do_getrf<decltype(t)>(m, n, A, lda, ipiv, info); });
  }
  cusolverStatus_t getrs(Precision p, cublasOperation_t trans, int n, int nrhs, const void* A, int lda, const int* ipiv,
                         void* B, int ldb, int* info) override {
    return dispatch(p, [&](auto t) { return do_getrs<decltype(t)>(trans, n, nrhs, A, lda, ipiv, B, ldb, info); });
  }
  cusolverStatus_t potrf(Precision p, cublasFillMode_t uplo, int n, void* A, int lda, int* info) override {
    return dispatch(p, [&](auto t) { return do_potrf<decltype(t)>(uplo, n, A, lda, info); });
  }
  cusolverStatus_t potrs(Precision p, cublasFillMode_t uplo, int n, int nrhs, const void* A, int lda, void* B, int ldb,
                         int* info) override {
    return dispatch(p, [&](auto t) { return do_potrs<decltype(t)>(uplo, n, nrhs, A, lda, B, ldb, info); });
  }
  cusolverStatus_t geqrf(Precision p, int m, int n, void* A, int lda, void* tau, int* info) override {
    return dispatch(p, [&](auto t) { return do_geqrf<decltype(t)>(m, n, A, lda, tau, info); });
  }
  cusolverStatus_t ormqr(Precision p, cublasSideMode_t side, cublasOperation_t trans, int m, int n, int k,
                         const void* A, int lda, const void* tau, void* C, int ldc, int* info) override {
    return dispatch(p, [&](auto t) { return do_ormqr<decltype(t)>(side, trans, m, n, k, A, lda, tau, C, ldc, info); });
  }
};

}  // namespace

DenseSolverBackend& dense_solver_backend() {
  static auto* backend = new LapackeBackend();  // never destroyed, like the runtime
  return *backend;
}

}  // namespace solver
}  // namespace gc2cl
