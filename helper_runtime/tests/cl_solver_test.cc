// cusolverDn over host LAPACKE on device data: each factorisation checked by hand (P L U = A,
// L L^T = A, Q^T A = R, residuals of the solves), odd sizes, leading dimensions above the row
// count, operands at offsets, devInfo on a singular and an indefinite matrix, the workspace
// contract through MWCUSOLVERUtils.hpp, and stream order with two sub-device queues.
#include <catch2/catch.hpp>

#include <algorithm>
#include <complex>
#include <string>
#include <vector>

#include "MWCUSOLVERUtils.hpp"
#include "cusolverDn.h"
#include "library_test_util.h"
#include "test_env.h"

namespace {

using cf = std::complex<float>;
using cd = std::complex<double>;

// std::complex pointers as cuSOLVER's complex types; every other argument as it is.
template <class X> X cu(X x) { return x; }
inline cuComplex* cu(cf* p) { return reinterpret_cast<cuComplex*>(p); }
inline cuDoubleComplex* cu(cd* p) { return reinterpret_cast<cuDoubleComplex*>(p); }

#define GC2CL_DISPATCH(NAME, S, D, C, Z)                              \
  template <class T, class... A> cusolverStatus_t NAME(A... a) {     \
    if constexpr (std::is_same_v<T, float>) return S(cu(a)...);     \
    else if constexpr (std::is_same_v<T, double>) return D(cu(a)...); \
    else if constexpr (std::is_same_v<T, cf>) return C(cu(a)...);   \
    else return Z(cu(a)...);                                        \
  }
GC2CL_DISPATCH(getrf_size, cusolverDnSgetrf_bufferSize, cusolverDnDgetrf_bufferSize, cusolverDnCgetrf_bufferSize,
               cusolverDnZgetrf_bufferSize)
GC2CL_DISPATCH(getrf, cusolverDnSgetrf, cusolverDnDgetrf, cusolverDnCgetrf, cusolverDnZgetrf)
GC2CL_DISPATCH(getrs, cusolverDnSgetrs, cusolverDnDgetrs, cusolverDnCgetrs, cusolverDnZgetrs)
GC2CL_DISPATCH(potrf_size, cusolverDnSpotrf_bufferSize, cusolverDnDpotrf_bufferSize, cusolverDnCpotrf_bufferSize,
               cusolverDnZpotrf_bufferSize)
GC2CL_DISPATCH(potrf, cusolverDnSpotrf, cusolverDnDpotrf, cusolverDnCpotrf, cusolverDnZpotrf)
GC2CL_DISPATCH(potrs, cusolverDnSpotrs, cusolverDnDpotrs, cusolverDnCpotrs, cusolverDnZpotrs)
GC2CL_DISPATCH(geqrf_size, cusolverDnSgeqrf_bufferSize, cusolverDnDgeqrf_bufferSize, cusolverDnCgeqrf_bufferSize,
               cusolverDnZgeqrf_bufferSize)
GC2CL_DISPATCH(geqrf, cusolverDnSgeqrf, cusolverDnDgeqrf, cusolverDnCgeqrf, cusolverDnZgeqrf)
GC2CL_DISPATCH(ormqr_size, cusolverDnSormqr_bufferSize, cusolverDnDormqr_bufferSize, cusolverDnCunmqr_bufferSize,
               cusolverDnZunmqr_bufferSize)
GC2CL_DISPATCH(ormqr, cusolverDnSormqr, cusolverDnDormqr, cusolverDnCunmqr, cusolverDnZunmqr)
#undef GC2CL_DISPATCH

struct Solver {
  cusolverDnHandle_t h = nullptr;
  Solver() { REQUIRE(cusolverDnCreate(&h) == CUSOLVER_STATUS_SUCCESS); }
  ~Solver() { cusolverDnDestroy(h); }
};

template <class T> T conj_if(T v, bool c) {
  if constexpr (std::is_same_v<T, cf> || std::is_same_v<T, cd>) return c ? std::conj(v) : v;
  return v;
}

// C = op(A) B for column-major matrices (dense, leading dimensions given).
template <class T> std::vector<T> multiply(const std::vector<T>& a, int lda, cublasOperation_t op,
                                           const std::vector<T>& b, int ldb, int m, int k, int n) {
  std::vector<T> c(static_cast<size_t>(m) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      T s = 0;
      for (int p = 0; p < k; ++p)
        s += (op == CUBLAS_OP_N ? a[i + p * lda] : conj_if(a[p + i * lda], op == CUBLAS_OP_C)) * b[p + j * ldb];
      c[i + j * m] = s;
    }
  return c;
}

// The operation that undoes Q: Q^T for real, Q^H for complex.
template <class T> constexpr cublasOperation_t adjoint() {
  return std::is_same_v<T, cf> || std::is_same_v<T, cd> ? CUBLAS_OP_C : CUBLAS_OP_T;
}

// The leading rows x cols block of a column-major matrix, densely packed.
template <class T> std::vector<T> block(const std::vector<T>& a, int lda, int rows, int cols) {
  std::vector<T> out(static_cast<size_t>(rows) * cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) out[i + j * rows] = a[i + j * lda];
  return out;
}

int device_int(const DeviceArray<int>& d) {
  const auto v = d.download();
  return v.empty() ? -999 : v[0];
}

template <class T> void lu_solve(cublasOperation_t trans) {
  const int n = 7, lda = 9, nrhs = 3, ldb = 8;
  auto a = random_vector<T>(static_cast<size_t>(lda) * n, 21);
  auto b = random_vector<T>(static_cast<size_t>(ldb) * nrhs, 22);
  DeviceArray<T> da(a.size()), db(b.size());
  DeviceArray<int> dpiv(n), dinfo(1);
  REQUIRE((da.upload(a) && db.upload(b)));
  Solver s;
  int lwork = 0;
  REQUIRE(getrf_size<T>(s.h, n, n, da.get(), lda, &lwork) == CUSOLVER_STATUS_SUCCESS);
  REQUIRE(lwork >= 1);
  DeviceArray<T> work(static_cast<size_t>(lwork));
  REQUIRE(getrf<T>(s.h, n, n, da.get(), lda, work.get(), dpiv.get(), dinfo.get()) == CUSOLVER_STATUS_SUCCESS);
  CHECK(device_int(dinfo) == 0);
  // P L U must give back A: apply the row swaps of ipiv (1-based, in order) to L U, backwards.
  const auto lu = da.download();
  const auto piv = dpiv.download();
  std::vector<T> l(static_cast<size_t>(n) * n), u(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (i > j) l[i + j * n] = lu[i + j * lda];
      if (i == j) l[i + j * n] = 1;
      if (i <= j) u[i + j * n] = lu[i + j * lda];
    }
  auto plu = multiply(l, n, CUBLAS_OP_N, u, n, n, n, n);
  for (int r = n - 1; r >= 0; --r)
    for (int j = 0; j < n; ++j) std::swap(plu[r + j * n], plu[(piv[r] - 1) + j * n]);
  CHECK(relative_error(plu, block(a, lda, n, n)) <= 10 * tolerance<T>());

  REQUIRE(getrs<T>(s.h, trans, n, nrhs, da.get(), lda, dpiv.get(), db.get(), ldb, dinfo.get()) ==
          CUSOLVER_STATUS_SUCCESS);
  CHECK(device_int(dinfo) == 0);
  // Residual: op(A) X must give back B.
  const auto x = db.download();
  const auto ax = multiply(a, lda, trans, x, ldb, n, n, nrhs);
  INFO("trans " << trans);
  CHECK(relative_error(ax, block(b, ldb, n, nrhs)) <= 100 * tolerance<T>());
}

template <class T> void lu_singular() {
  const int n = 5;
  auto a = random_vector<T>(static_cast<size_t>(n) * n, 23);
  for (int i = 0; i < n; ++i) a[i + 2 * n] = 0;  // column 3 (1-based) is zero: U(3,3) is exactly 0
  DeviceArray<T> da(a.size()), work(1);
  DeviceArray<int> dpiv(n), dinfo(1);
  REQUIRE(da.upload(a));
  Solver s;
  REQUIRE(getrf<T>(s.h, n, n, da.get(), n, work.get(), dpiv.get(), dinfo.get()) == CUSOLVER_STATUS_SUCCESS);
  CHECK(device_int(dinfo) == 3);
}
}  // namespace

TEST_CASE("cusolverDn?getrf / ?getrs in S/D/C/Z: P L U = A, solves with N, T (and C), devInfo on a singular matrix",
          "[cl][solver]") {
  ScopedEnv env({});
  lu_solve<double>(CUBLAS_OP_N);
  lu_solve<double>(CUBLAS_OP_T);
  lu_solve<float>(CUBLAS_OP_N);
  lu_solve<float>(CUBLAS_OP_T);
  for (auto trans : {CUBLAS_OP_N, CUBLAS_OP_T, CUBLAS_OP_C}) {
    lu_solve<cf>(trans);
    lu_solve<cd>(trans);
  }
  lu_singular<double>();
  lu_singular<float>();
  lu_singular<cf>();
  lu_singular<cd>();
}

namespace {
template <class T> void cholesky(cublasFillMode_t uplo) {
  const int n = 6, lda = 7, nrhs = 2, ldb = 6;
  // A = M^H M + n I is Hermitian (symmetric) positive definite.
  const auto mm = random_vector<T>(static_cast<size_t>(n) * n, 24);
  auto spd = multiply(mm, n, adjoint<T>(), mm, n, n, n, n);
  std::vector<T> a(static_cast<size_t>(lda) * n, T(99));  // the padding rows must stay untouched
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) a[i + j * lda] = spd[i + j * n] + (i == j ? T(n) : T(0));
  auto b = random_vector<T>(static_cast<size_t>(ldb) * nrhs, 25);
  DeviceArray<T> da(a.size()), db(b.size());
  DeviceArray<int> dinfo(1);
  REQUIRE((da.upload(a) && db.upload(b)));
  Solver s;
  int lwork = 0;
  REQUIRE(potrf_size<T>(s.h, uplo, n, da.get(), lda, &lwork) == CUSOLVER_STATUS_SUCCESS);
  DeviceArray<T> work(static_cast<size_t>(lwork));
  REQUIRE(potrf<T>(s.h, uplo, n, da.get(), lda, work.get(), lwork, dinfo.get()) == CUSOLVER_STATUS_SUCCESS);
  CHECK(device_int(dinfo) == 0);
  const auto f = da.download();
  // L L^H (lower) or U^H U (upper) from the factor's triangle must give back A.
  std::vector<T> tri(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (uplo == CUBLAS_FILL_MODE_LOWER ? i >= j : i <= j) tri[i + j * n] = f[i + j * lda];
  std::vector<T> tri_t(tri.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) tri_t[i + j * n] = conj_if(tri[j + i * n], true);
  const auto rebuilt = uplo == CUBLAS_FILL_MODE_LOWER ? multiply(tri, n, CUBLAS_OP_N, tri_t, n, n, n, n)
                                                      : multiply(tri_t, n, CUBLAS_OP_N, tri, n, n, n, n);
  CHECK(relative_error(rebuilt, block(a, lda, n, n)) <= 10 * tolerance<T>());
  CHECK(f[n] == T(99));  // row n of column 0 lies between lda-strided columns

  REQUIRE(potrs<T>(s.h, uplo, n, nrhs, da.get(), lda, db.get(), ldb, dinfo.get()) == CUSOLVER_STATUS_SUCCESS);
  CHECK(device_int(dinfo) == 0);
  const auto ax = multiply(a, lda, CUBLAS_OP_N, db.download(), ldb, n, n, nrhs);
  INFO("uplo " << uplo);
  CHECK(relative_error(ax, block(b, ldb, n, nrhs)) <= 100 * tolerance<T>());
}

template <class T> void cholesky_indefinite() {
  std::vector<T> a = {4, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 2};  // diag(4, 1, -1, 2)
  DeviceArray<T> da(a.size()), work(1);
  DeviceArray<int> dinfo(1);
  REQUIRE(da.upload(a));
  Solver s;
  REQUIRE(potrf<T>(s.h, CUBLAS_FILL_MODE_LOWER, 4, da.get(), 4, work.get(), 1, dinfo.get()) ==
          CUSOLVER_STATUS_SUCCESS);
  CHECK(device_int(dinfo) == 3);  // the leading minor of order 3 is not positive
}
}  // namespace

TEST_CASE("cusolverDn?potrf / ?potrs in S/D/C/Z: L L^H = A, U^H U = A, residuals, devInfo on an indefinite matrix",
          "[cl][solver]") {
  ScopedEnv env({});
  for (auto uplo : {CUBLAS_FILL_MODE_LOWER, CUBLAS_FILL_MODE_UPPER}) {
    cholesky<double>(uplo);
    cholesky<float>(uplo);
    cholesky<cf>(uplo);
    cholesky<cd>(uplo);
  }
  cholesky_indefinite<double>();
  cholesky_indefinite<float>();
  cholesky_indefinite<cd>();
}

namespace {
template <class T> void qr() {
  const int m = 7, n = 4, lda = 9;
  const auto a = random_vector<T>(static_cast<size_t>(lda) * n, 26);
  DeviceArray<T> da(a.size()), dc(a.size()), dtau(n);
  DeviceArray<int> dinfo(1);
  REQUIRE((da.upload(a) && dc.upload(a)));
  Solver s;
  int lwork = 0, lwork_ormqr = 0;
  REQUIRE(geqrf_size<T>(s.h, m, n, da.get(), lda, &lwork) == CUSOLVER_STATUS_SUCCESS);
  DeviceArray<T> work(static_cast<size_t>(lwork));
  REQUIRE(geqrf<T>(s.h, m, n, da.get(), lda, dtau.get(), work.get(), lwork, dinfo.get()) == CUSOLVER_STATUS_SUCCESS);
  CHECK(device_int(dinfo) == 0);
  // Q^T A (Q^H A) must be R: geqrf's upper triangle, zeros below.
  REQUIRE(ormqr_size<T>(s.h, CUBLAS_SIDE_LEFT, adjoint<T>(), m, n, n, da.get(), lda, dtau.get(), dc.get(), lda,
                        &lwork_ormqr) == CUSOLVER_STATUS_SUCCESS);
  DeviceArray<T> work2(static_cast<size_t>(lwork_ormqr));
  REQUIRE(ormqr<T>(s.h, CUBLAS_SIDE_LEFT, adjoint<T>(), m, n, n, da.get(), lda, dtau.get(), dc.get(), lda, work2.get(),
                   lwork_ormqr, dinfo.get()) == CUSOLVER_STATUS_SUCCESS);
  CHECK(device_int(dinfo) == 0);
  const auto f = da.download(), qta = dc.download();
  std::vector<T> r(static_cast<size_t>(m) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i) r[i + j * m] = f[i + j * lda];
  CHECK(relative_error(block(qta, lda, m, n), r) <= 10 * tolerance<T>());
  // And Q (Q^T A) gives A back.
  REQUIRE(ormqr<T>(s.h, CUBLAS_SIDE_LEFT, CUBLAS_OP_N, m, n, n, da.get(), lda, dtau.get(), dc.get(), lda, work2.get(),
                   lwork_ormqr, dinfo.get()) == CUSOLVER_STATUS_SUCCESS);
  CHECK(relative_error(block(dc.download(), lda, m, n), block(a, lda, m, n)) <= 10 * tolerance<T>());
}
}  // namespace

TEST_CASE("cusolverDn?geqrf / ?ormqr / ?unmqr: Q^T A = R (Q^H A) and Q R = A on a tall matrix", "[cl][solver]") {
  ScopedEnv env({});
  qr<double>();
  qr<float>();
  qr<cf>();
  qr<cd>();
}

TEST_CASE("cuSOLVER argument and workspace errors", "[cl][solver]") {
  ScopedEnv env({});
  Solver s;
  DeviceArray<double> a(16, 0, 0), work(1);  // no slack after A
  DeviceArray<int> piv(4), info(1);
  double host_work[4];
  CHECK(cusolverDnDgetrf(nullptr, 4, 4, a.get(), 4, work.get(), piv.get(), info.get()) ==
        CUSOLVER_STATUS_NOT_INITIALIZED);
  CHECK(cusolverDnDgetrf(s.h, 4, 4, a.get(), 3, work.get(), piv.get(), info.get()) == CUSOLVER_STATUS_INVALID_VALUE);
  CHECK(cusolverDnDgetrf(s.h, 4, 4, a.get(), 4, work.get(), nullptr, info.get()) == CUSOLVER_STATUS_NOT_SUPPORTED);
  CHECK(cusolverDnDpotrf(s.h, CUBLAS_FILL_MODE_LOWER, 4, a.get(), 4, work.get(), 0, info.get()) ==
        CUSOLVER_STATUS_INVALID_VALUE);  // Lwork below what _bufferSize answers
  CHECK(std::string(gc2cl::library_error_detail()).find("Lwork") != std::string::npos);
  CHECK(cusolverDnDpotrf(s.h, CUBLAS_FILL_MODE_LOWER, 4, a.get(), 4, host_work, 4, info.get()) ==
        CUSOLVER_STATUS_INVALID_VALUE);  // a host workspace
  CHECK(cusolverDnDgetrf(s.h, 5, 4, a.get(), 5, work.get(), piv.get(), info.get()) ==
        CUSOLVER_STATUS_INVALID_VALUE);  // A runs past its allocation
  DeviceArray<cuDoubleComplex> z(16), zwork(1), ztau(4);
  CHECK(cusolverDnZunmqr(s.h, CUBLAS_SIDE_LEFT, CUBLAS_OP_T, 4, 4, 4, z.get(), 4, ztau.get(), z.get(), 4, zwork.get(),
                         1, info.get()) == CUSOLVER_STATUS_INVALID_VALUE);  // unmqr takes N or C, not T
  const char* name = nullptr;
  cusolverGetErrorName(CUSOLVER_STATUS_INVALID_VALUE, &name);
  CHECK(std::string(name) == "CUSOLVER_STATUS_INVALID_VALUE");
}

TEST_CASE("MWCUSOLVERUtils workspace flow, in stream order with two sub-device queues", "[cl][solver][clusters]") {
  ScopedEnv env({{"GC2CL_CLUSTERS", "2"}});
  cusolverEnsureInitialization();
  const int n = 3;
  std::vector<double> a = {2, 1, 0, 1, 3, 1, 0, 1, 4}, b = {1, 2, 3};
  DeviceArray<double> da(a.size()), db(b.size());
  DeviceArray<int> dpiv(n), dinfo(1);
  REQUIRE((da.upload(a) && db.upload(b)));
  REQUIRE(cusolverDnDgetrf_bufferSize(getCuSolverGlobalHandle(), n, n, da.get(), n, getCuSolverWorkspaceReq()) ==
          CUSOLVER_STATUS_SUCCESS);
  setCuSolverWorkspaceTypeSize(8);
  cusolverInitWorkspace();
  REQUIRE(getCuSolverWorkspaceBuff() != nullptr);
  CHECK(getCuSolverWorkspaceSize() == *getCuSolverWorkspaceReq());
  REQUIRE(cusolverDnDgetrf(getCuSolverGlobalHandle(), n, n, da.get(), n,
                           static_cast<double*>(getCuSolverWorkspaceBuff()), dpiv.get(), dinfo.get()) ==
          CUSOLVER_STATUS_SUCCESS);
  REQUIRE(cusolverDnDgetrs(getCuSolverGlobalHandle(), CUBLAS_OP_N, n, 1, da.get(), n, dpiv.get(), db.get(), n,
                           dinfo.get()) == CUSOLVER_STATUS_SUCCESS);
  CHECK(relative_error(multiply(a, n, CUBLAS_OP_N, db.download(), n, n, n, 1), b) <= 1e-12);
  cusolverDestroyWorkspace();
  cusolverEnsureDestruction();
}
