// cuBLAS over CLBlast on a real OpenCL device, each call family against a naive column-major loop
// reference: S/D/C/Z, odd sizes, leading dimensions above the row count, operands at offsets inside
// their allocations, every transpose, host and device pointer modes, and the error statuses.
#include <catch2/catch.hpp>

#include <complex>
#include <vector>

#include "cublas_v2.h"
#include "library_test_util.h"
#include "test_env.h"

namespace {
using cf = std::complex<float>;
using cd = std::complex<double>;

// cuBLAS's element type for a test type.
template <class T> struct Cu { using type = T; };
template <> struct Cu<cf> { using type = cuComplex; };
template <> struct Cu<cd> { using type = cuDoubleComplex; };
template <class T> auto cu(T* p) { return reinterpret_cast<typename Cu<T>::type*>(p); }
template <class T> auto cu(const T* p) { return reinterpret_cast<const typename Cu<T>::type*>(p); }

template <class T> T conj_if(T v, bool c) {
  if constexpr (std::is_same_v<T, cf> || std::is_same_v<T, cd>) return c ? std::conj(v) : v;
  return v;
}

// op(A)(i, j) for a column-major A with leading dimension ld.
template <class T> T op_at(const std::vector<T>& a, int ld, cublasOperation_t op, int i, int j) {
  return op == CUBLAS_OP_N ? a[i + j * ld] : conj_if(a[j + i * ld], op == CUBLAS_OP_C);
}

#define GC2CL_DISPATCH(NAME, S, D, C, Z)                                                    \
  template <class T, class... A> cublasStatus_t NAME(A... a) {                             \
    if constexpr (std::is_same_v<T, float>) return S(a...);                               \
    else if constexpr (std::is_same_v<T, double>) return D(a...);                         \
    else if constexpr (std::is_same_v<T, cf>) return C(a...);                             \
    else return Z(a...);                                                                  \
  }
GC2CL_DISPATCH(gemm, cublasSgemm, cublasDgemm, cublasCgemm, cublasZgemm)
GC2CL_DISPATCH(gemv, cublasSgemv, cublasDgemv, cublasCgemv, cublasZgemv)
GC2CL_DISPATCH(trsm, cublasStrsm, cublasDtrsm, cublasCtrsm, cublasZtrsm)
GC2CL_DISPATCH(axpy, cublasSaxpy, cublasDaxpy, cublasCaxpy, cublasZaxpy)
GC2CL_DISPATCH(scal, cublasSscal, cublasDscal, cublasCscal, cublasZscal)
GC2CL_DISPATCH(iamax, cublasIsamax, cublasIdamax, cublasIcamax, cublasIzamax)
GC2CL_DISPATCH(iamin, cublasIsamin, cublasIdamin, cublasIcamin, cublasIzamin)
GC2CL_DISPATCH(nrm2, cublasSnrm2, cublasDnrm2, cublasScnrm2, cublasDznrm2)
GC2CL_DISPATCH(asum, cublasSasum, cublasDasum, cublasScasum, cublasDzasum)
GC2CL_DISPATCH(dot, cublasSdot, cublasDdot, cublasCdotu, cublasZdotu)
GC2CL_DISPATCH(ger, cublasSger, cublasDger, cublasCgeru, cublasZgeru)
GC2CL_DISPATCH(copy, cublasScopy, cublasDcopy, cublasCcopy, cublasZcopy)
#undef GC2CL_DISPATCH

struct Handle {
  cublasHandle_t h = nullptr;
  Handle() { REQUIRE(cublasCreate(&h) == CUBLAS_STATUS_SUCCESS); }
  ~Handle() { cublasDestroy(h); }
};

template <class T> void check_gemm(cublasOperation_t ta, cublasOperation_t tb) {
  const int m = 7, n = 5, k = 3;
  const int lda = (ta == CUBLAS_OP_N ? m : k) + 2, ldb = (tb == CUBLAS_OP_N ? k : n) + 1, ldc = m + 3;
  const int a_cols = ta == CUBLAS_OP_N ? k : m, b_cols = tb == CUBLAS_OP_N ? n : k;
  auto a = random_vector<T>(static_cast<size_t>(lda) * a_cols, 1);
  auto b = random_vector<T>(static_cast<size_t>(ldb) * b_cols, 2);
  auto c = random_vector<T>(static_cast<size_t>(ldc) * n, 3);
  const T alpha = T(0.75), beta = T(-0.5);
  std::vector<T> want = c;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      T s{};
      for (int p = 0; p < k; ++p) s += op_at(a, lda, ta, i, p) * op_at(b, ldb, tb, p, j);
      want[i + j * ldc] = alpha * s + beta * c[i + j * ldc];
    }
  DeviceArray<T> da(a.size()), db(b.size()), dc(c.size());
  REQUIRE((da.upload(a) && db.upload(b) && dc.upload(c)));
  Handle h;
  REQUIRE(gemm<T>(h.h, ta, tb, m, n, k, cu(&alpha), cu(da.get()), lda, cu(db.get()), ldb, cu(&beta), cu(dc.get()),
                  ldc) == CUBLAS_STATUS_SUCCESS);
  const double err = relative_error(dc.download(), want);
  INFO("transa " << ta << " transb " << tb << " error " << err << " " << gc2cl::library_error_detail());
  CHECK(err <= tolerance<T>());
}

template <class T> void gemm_all_transposes() {
  std::vector<cublasOperation_t> ops = {CUBLAS_OP_N, CUBLAS_OP_T};
  if constexpr (!std::is_same_v<T, float> && !std::is_same_v<T, double>) ops.push_back(CUBLAS_OP_C);
  for (auto ta : ops)
    for (auto tb : ops) check_gemm<T>(ta, tb);
}
}  // namespace

TEST_CASE("cublas?gemm matches the loop reference for every transpose", "[cl][blas]") {
  ScopedEnv env({});
  gemm_all_transposes<float>();
  gemm_all_transposes<double>();
  gemm_all_transposes<cf>();
  gemm_all_transposes<cd>();
}

namespace {
template <class T> void check_gemv(cublasOperation_t trans) {
  const int m = 6, n = 9, lda = 8, incx = 2, incy = 3;
  const int xl = trans == CUBLAS_OP_N ? n : m, yl = trans == CUBLAS_OP_N ? m : n;
  auto a = random_vector<T>(static_cast<size_t>(lda) * n, 4);
  auto x = random_vector<T>(static_cast<size_t>(xl) * incx, 5);
  auto y = random_vector<T>(static_cast<size_t>(yl) * incy, 6);
  const T alpha = T(1.25), beta = T(0.5);
  std::vector<T> want = y;
  for (int i = 0; i < yl; ++i) {
    T s{};
    for (int p = 0; p < xl; ++p) s += op_at(a, lda, trans, i, p) * x[p * incx];
    want[i * incy] = alpha * s + beta * y[i * incy];
  }
  DeviceArray<T> da(a.size()), dx(x.size()), dy(y.size());
  REQUIRE((da.upload(a) && dx.upload(x) && dy.upload(y)));
  Handle h;
  REQUIRE(gemv<T>(h.h, trans, m, n, cu(&alpha), cu(da.get()), lda, cu(dx.get()), incx, cu(&beta), cu(dy.get()),
                  incy) == CUBLAS_STATUS_SUCCESS);
  INFO("trans " << trans);
  CHECK(relative_error(dy.download(), want) <= tolerance<T>());
}

template <class T> void check_trsm(cublasSideMode_t side, cublasFillMode_t uplo, cublasOperation_t trans) {
  const int m = 5, n = 4, order = side == CUBLAS_SIDE_LEFT ? m : n, lda = order + 1, ldb = m + 2;
  // A well-conditioned triangle: a dominant diagonal.
  auto a = random_vector<T>(static_cast<size_t>(lda) * order, 7);
  for (int i = 0; i < order; ++i) a[i + i * lda] += T(4);
  auto want = random_vector<T>(static_cast<size_t>(ldb) * n, 8);  // the solution X
  const T alpha = T(2);
  // B = op(A) X / alpha (left) or X op(A) / alpha (right), with A's other triangle ignored.
  auto tri = [&](int i, int j) {
    const T v = op_at(a, lda, trans, i, j);
    const bool upper_of_op = (uplo == CUBLAS_FILL_MODE_UPPER) == (trans == CUBLAS_OP_N);
    return (upper_of_op ? i <= j : i >= j) ? v : T(0);
  };
  std::vector<T> b = want;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      T s{};
      if (side == CUBLAS_SIDE_LEFT)
        for (int p = 0; p < m; ++p) s += tri(i, p) * want[p + j * ldb];
      else
        for (int p = 0; p < n; ++p) s += want[i + p * ldb] * tri(p, j);
      b[i + j * ldb] = s / alpha;
    }
  DeviceArray<T> da(a.size()), db(b.size());
  REQUIRE((da.upload(a) && db.upload(b)));
  Handle h;
  REQUIRE(trsm<T>(h.h, side, uplo, trans, CUBLAS_DIAG_NON_UNIT, m, n, cu(&alpha), cu(da.get()), lda, cu(db.get()),
                  ldb) == CUBLAS_STATUS_SUCCESS);
  INFO("side " << side << " uplo " << uplo << " trans " << trans);
  // A triangular solve loses a little more than a product: a 10x looser bound.
  CHECK(relative_error(db.download(), want) <= 10 * tolerance<T>());
}

template <class T> void level2_and_trsm() {
  check_gemv<T>(CUBLAS_OP_N);
  check_gemv<T>(CUBLAS_OP_T);
  for (auto side : {CUBLAS_SIDE_LEFT, CUBLAS_SIDE_RIGHT})
    for (auto uplo : {CUBLAS_FILL_MODE_LOWER, CUBLAS_FILL_MODE_UPPER})
      for (auto trans : {CUBLAS_OP_N, CUBLAS_OP_T}) check_trsm<T>(side, uplo, trans);
}
}  // namespace

TEST_CASE("cublas?gemv and cublas?trsm match the loop reference", "[cl][blas]") {
  ScopedEnv env({});
  level2_and_trsm<float>();
  level2_and_trsm<double>();
  level2_and_trsm<cf>();
  level2_and_trsm<cd>();
}

namespace {
template <class T> void check_ger() {
  const int m = 5, n = 3, lda = 7;
  auto x = random_vector<T>(m, 9), y = random_vector<T>(2 * n, 10), a = random_vector<T>(lda * n, 11);
  const T alpha = T(-1.5);
  std::vector<T> want = a;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) want[i + j * lda] += alpha * x[i] * y[2 * j];
  DeviceArray<T> dx(x.size()), dy(y.size()), da(a.size());
  REQUIRE((dx.upload(x) && dy.upload(y) && da.upload(a)));
  Handle h;
  REQUIRE(ger<T>(h.h, m, n, cu(&alpha), cu(dx.get()), 1, cu(dy.get()), 2, cu(da.get()), lda) == CUBLAS_STATUS_SUCCESS);
  CHECK(relative_error(da.download(), want) <= tolerance<T>());
}

// axpy, scal, copy, dot, nrm2, asum, i?amax, i?amin in one pointer mode.
template <class T> void check_level1(cublasPointerMode_t mode) {
  using R = typename Real<T>::type;
  const int n = 11, incx = 2;
  auto x = random_vector<T>(n * incx, 12), y = random_vector<T>(n, 13);
  x[6 * incx] = T(3);    // the largest magnitude, at 1-based index 7
  x[4 * incx] = T(0.01);  // the smallest, at 1-based index 5
  const T alpha = T(0.5);
  std::vector<T> axpy_want = y, scal_want = x, copy_want(n);
  T dot_want{};
  R nrm_want = 0, asum_want = 0;
  for (int i = 0; i < n; ++i) {
    axpy_want[i] += alpha * x[i * incx];
    scal_want[i * incx] *= alpha;
    copy_want[i] = x[i * incx];
    dot_want += x[i * incx] * y[i];
    nrm_want += std::norm(x[i * incx]);
    asum_want += std::abs(std::real(x[i * incx])) + std::abs(std::imag(x[i * incx]));
  }
  nrm_want = std::sqrt(nrm_want);
  DeviceArray<T> dx(x.size()), dy(y.size()), dcopy(n), dalpha(1);
  DeviceArray<T> dres(1);
  DeviceArray<R> dreal(1);
  DeviceArray<int> dindex(1);
  REQUIRE((dx.upload(x) && dy.upload(y) && dalpha.upload({alpha})));
  Handle h;
  REQUIRE(cublasSetPointerMode(h.h, mode) == CUBLAS_STATUS_SUCCESS);
  const bool dev = mode == CUBLAS_POINTER_MODE_DEVICE;
  const T* alpha_arg = dev ? dalpha.get() : &alpha;
  T dot_got{};
  R nrm_got = 0, asum_got = 0;
  int imax = 0, imin = 0;
  CHECK(dot<T>(h.h, n, cu(dx.get()), incx, cu(dy.get()), 1, cu(dev ? dres.get() : &dot_got)) == CUBLAS_STATUS_SUCCESS);
  if (dev) dot_got = dres.download().at(0);
  CHECK(nrm2<T>(h.h, n, cu(dx.get()), incx, dev ? dreal.get() : &nrm_got) == CUBLAS_STATUS_SUCCESS);
  if (dev) nrm_got = dreal.download().at(0);
  CHECK(asum<T>(h.h, n, cu(dx.get()), incx, dev ? dreal.get() : &asum_got) == CUBLAS_STATUS_SUCCESS);
  if (dev) asum_got = dreal.download().at(0);
  CHECK(iamax<T>(h.h, n, cu(dx.get()), incx, dev ? dindex.get() : &imax) == CUBLAS_STATUS_SUCCESS);
  if (dev) imax = dindex.download().at(0);
  CHECK(iamin<T>(h.h, n, cu(dx.get()), incx, dev ? dindex.get() : &imin) == CUBLAS_STATUS_SUCCESS);
  if (dev) imin = dindex.download().at(0);
  CHECK(axpy<T>(h.h, n, cu(alpha_arg), cu(dx.get()), incx, cu(dy.get()), 1) == CUBLAS_STATUS_SUCCESS);
  CHECK(copy<T>(h.h, n, cu(dx.get()), incx, cu(dcopy.get()), 1) == CUBLAS_STATUS_SUCCESS);
  CHECK(scal<T>(h.h, n, cu(alpha_arg), cu(dx.get()), incx) == CUBLAS_STATUS_SUCCESS);
  INFO("pointer mode " << mode << ": " << gc2cl::library_error_detail());
  CHECK(relative_error(std::vector<T>{dot_got}, {dot_want}) <= tolerance<T>());
  CHECK(relative_error(std::vector<R>{nrm_got}, {nrm_want}) <= tolerance<T>());
  CHECK(relative_error(std::vector<R>{asum_got}, {asum_want}) <= tolerance<T>());
  CHECK(imax == 7);
  CHECK(imin == 5);
  CHECK(relative_error(dy.download(), axpy_want) <= tolerance<T>());
  CHECK(relative_error(dcopy.download(), copy_want) <= tolerance<T>());
  CHECK(relative_error(dx.download(), scal_want) <= tolerance<T>());
}

template <class T> void level1_and_ger() {
  check_ger<T>();
  check_level1<T>(CUBLAS_POINTER_MODE_HOST);
  check_level1<T>(CUBLAS_POINTER_MODE_DEVICE);
}
}  // namespace

TEST_CASE("cuBLAS level 1 and ger, host and device pointer modes", "[cl][blas]") {
  ScopedEnv env({});
  level1_and_ger<float>();
  level1_and_ger<double>();
  level1_and_ger<cf>();
  level1_and_ger<cd>();
}

TEST_CASE("cuBLAS quick returns: k = 0 scales C by beta, n = 0 touches nothing", "[cl][blas]") {
  ScopedEnv env({});
  std::vector<double> c = {1, 2, 3, 4, 5, 6};  // 2 x 2 with ldc 3
  DeviceArray<double> dc(c.size());
  REQUIRE(dc.upload(c));
  Handle h;
  const double alpha = 1, beta = 2;
  REQUIRE(cublasDgemm(h.h, CUBLAS_OP_N, CUBLAS_OP_N, 2, 2, 0, &alpha, dc.get(), 2, dc.get(), 1, &beta, dc.get(), 3) ==
          CUBLAS_STATUS_SUCCESS);
  CHECK(dc.download() == std::vector<double>{2, 4, 3, 8, 10, 6});
  int index = -1;
  CHECK(cublasIdamax(h.h, 0, dc.get(), 1, &index) == CUBLAS_STATUS_SUCCESS);
  CHECK(index == 0);
}

TEST_CASE("cuBLAS errors: null handle, unknown or short pointers, negative increments", "[cl][blas]") {
  ScopedEnv env({});
  DeviceArray<float> x(4, 0, 0);
  float alpha = 1, host[4] = {};
  CHECK(cublasSaxpy(nullptr, 4, &alpha, x.get(), 1, x.get(), 1) == CUBLAS_STATUS_NOT_INITIALIZED);
  Handle h;
  CHECK(cublasSaxpy(h.h, 4, &alpha, host, 1, x.get(), 1) == CUBLAS_STATUS_INVALID_VALUE);
  CHECK(std::string(gc2cl::library_error_detail()).find("not inside a live device allocation") != std::string::npos);
  CHECK(cublasSaxpy(h.h, 5, &alpha, x.get(), 1, x.get(), 1) == CUBLAS_STATUS_INVALID_VALUE);  // one past the end
  CHECK(cublasSaxpy(h.h, 4, &alpha, x.get(), -1, x.get(), 1) == CUBLAS_STATUS_NOT_SUPPORTED);
  CHECK(cublasSgemm(h.h, CUBLAS_OP_N, CUBLAS_OP_N, 2, 2, 2, &alpha, x.get(), 1, x.get(), 2, &alpha, x.get(), 2) ==
        CUBLAS_STATUS_INVALID_VALUE);  // lda below m
  CHECK(std::string(cublasGetStatusName(CUBLAS_STATUS_INVALID_VALUE)) == "CUBLAS_STATUS_INVALID_VALUE");
}

TEST_CASE("cuBLAS keeps stream order with two sub-device queues", "[cl][blas][clusters]") {
  ScopedEnv env({{"GC2CL_CLUSTERS", "2"}});
  check_gemm<double>(CUBLAS_OP_T, CUBLAS_OP_N);
}
