// The CPU reference's cuFFT, cuBLAS and cuSOLVER against answers worked out by hand or by a naive
// DFT: verify compares a translation with these, so a shared misreading of CUDA's semantics
// (direction, normalisation, layouts, transposes, pivots) would pass there and must fail here.
#include "cuda_reference.h"
#include "cublas_v2.h"
#include "cufft.h"
#include "cusolverDn.h"
#include "lapacke.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace {

// Device arrays a test did not free are freed when the program ends (LeakSanitizer runs in CI).
struct DeviceArrays {
  std::vector<void*> made;
  ~DeviceArrays() {
    for (void* p : made)
      if (gc2cl_ref::allocations().count(reinterpret_cast<std::uintptr_t>(p)) != 0) cudaFree(p);
  }
};

template <class T> T* device(const std::vector<T>& host) {
  T* p = nullptr;
  REQUIRE(cudaMalloc(&p, host.size() * sizeof(T)) == cudaSuccess);
  static DeviceArrays arrays;  // constructed after the reference's allocation table: destroyed first
  arrays.made.push_back(p);
  std::memcpy(p, host.data(), host.size() * sizeof(T));
  return p;
}

// X[k] = sum_j x[j] exp(-2 pi i j k / n): cuFFT's unnormalised forward transform.
std::vector<cuDoubleComplex> naive_dft(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<cuDoubleComplex> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    double re = 0, im = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double a = -2.0 * M_PI * static_cast<double>(j * k) / static_cast<double>(n);
      re += x[j] * std::cos(a);
      im += x[j] * std::sin(a);
    }
    out[k] = {re, im};
  }
  return out;
}

}  // namespace

TEST_CASE("reference cuFFT: Z2Z forward is unnormalised with exp(-i...), inverse multiplies by n", "[reference]") {
  const int n = 8;
  std::vector<cuDoubleComplex> x(n);
  for (int k = 0; k < n; ++k) x[k] = {std::cos(2 * M_PI * 3 * k / n), std::sin(2 * M_PI * 3 * k / n)};
  cuDoubleComplex* d = device(x);
  cufftHandle plan;
  REQUIRE(cufftPlan1d(&plan, n, CUFFT_Z2Z, 1) == CUFFT_SUCCESS);
  REQUIRE(cufftExecZ2Z(plan, d, d, CUFFT_FORWARD) == CUFFT_SUCCESS);
  for (int k = 0; k < n; ++k) {
    CHECK(d[k].x == Approx(k == 3 ? 8.0 : 0.0).margin(1e-12));
    CHECK(d[k].y == Approx(0.0).margin(1e-12));
  }
  REQUIRE(cufftExecZ2Z(plan, d, d, CUFFT_INVERSE) == CUFFT_SUCCESS);
  for (int k = 0; k < n; ++k) CHECK(d[k].x == Approx(8.0 * x[k].x).margin(1e-12));
  CHECK(cufftDestroy(plan) == CUFFT_SUCCESS);
  CHECK(cufftExecZ2Z(plan, d, d, CUFFT_FORWARD) == CUFFT_INVALID_PLAN);
  cudaFree(d);
}

TEST_CASE("reference cuFFT: D2Z with an advanced layout (regseqRT's), then Z2D back", "[reference]") {
  // Two batches of n = 4 reals 6 apart (2 padding elements each), into rows of 3 complex 5 apart.
  int n = 4, idist = 6, odist = 5;
  const std::vector<double> rows[2] = {{1, 2, 3, 4}, {-1, 0.5, 7, 2}};
  std::vector<double> in(12, 99.0);
  for (int b = 0; b < 2; ++b)
    for (int j = 0; j < n; ++j) in[b * idist + j] = rows[b][j];
  double* din = device(in);
  cuDoubleComplex* dout = device(std::vector<cuDoubleComplex>(10, cuDoubleComplex{-5, -5}));
  cufftHandle plan;
  REQUIRE(cufftPlanMany(&plan, 1, &n, &idist, 1, idist, &odist, 1, odist, CUFFT_D2Z, 2) == CUFFT_SUCCESS);
  REQUIRE(cufftExecD2Z(plan, din, dout) == CUFFT_SUCCESS);
  for (int b = 0; b < 2; ++b) {
    const std::vector<cuDoubleComplex> want = naive_dft(rows[b]);
    for (int k = 0; k < 3; ++k) {
      CHECK(dout[b * odist + k].x == Approx(want[k].x).margin(1e-12));
      CHECK(dout[b * odist + k].y == Approx(want[k].y).margin(1e-12));
    }
    CHECK(dout[b * odist + 3].x == -5.0);  // between the rows: not written
  }
  CHECK(cufftExecZ2Z(plan, dout, dout, CUFFT_FORWARD) == CUFFT_INVALID_TYPE);
  // Z2D with the mirrored layout: n times the input, the complex input kept (out of place).
  cufftHandle back;
  REQUIRE(cufftPlanMany(&back, 1, &n, &odist, 1, odist, &idist, 1, idist, CUFFT_Z2D, 2) == CUFFT_SUCCESS);
  const cuDoubleComplex first = dout[1];
  REQUIRE(cufftExecZ2D(back, dout, din) == CUFFT_SUCCESS);
  CHECK(dout[1].x == first.x);
  for (int b = 0; b < 2; ++b)
    for (int j = 0; j < n; ++j) CHECK(din[b * idist + j] == Approx(4.0 * rows[b][j]).margin(1e-12));
  CHECK(din[4] == 99.0);
  cudaFree(din);
  cudaFree(dout);
}

TEST_CASE("reference cuFFT: in-place R2C pads real rows to 2 (n / 2 + 1); host memory is refused", "[reference]") {
  const std::vector<double> x = {3, 1, 4, 1, 5, 9};  // n = 6: rows of 8 doubles, 4 complex
  std::vector<double> padded(16, 0.0);
  for (int j = 0; j < 6; ++j) {
    padded[j] = x[j];
    padded[8 + j] = -x[j];
  }
  double* d = device(padded);
  cufftHandle plan;
  REQUIRE(cufftPlan1d(&plan, 6, CUFFT_D2Z, 2) == CUFFT_SUCCESS);
  REQUIRE(cufftExecD2Z(plan, d, reinterpret_cast<cuDoubleComplex*>(d)) == CUFFT_SUCCESS);
  const auto* z = reinterpret_cast<const cuDoubleComplex*>(d);
  const std::vector<cuDoubleComplex> want = naive_dft(x);
  for (int k = 0; k < 4; ++k) {
    CHECK(z[k].x == Approx(want[k].x).margin(1e-12));
    CHECK(z[4 + k].y == Approx(-want[k].y).margin(1e-12));
  }
  std::vector<double> host(16, 0.0);
  CHECK(cufftExecD2Z(plan, host.data(), reinterpret_cast<cuDoubleComplex*>(d)) == CUFFT_EXEC_FAILED);
  cudaFree(d);
}

TEST_CASE("reference cuFFT: single precision C2C and R2C (fftwf)", "[reference]") {
  const int n = 4;
  std::vector<cuComplex> impulse(n, cuComplex{0, 0});
  impulse[1] = {1, 0};
  cuComplex* d = device(impulse);
  cufftHandle plan;
  REQUIRE(cufftPlan1d(&plan, n, CUFFT_C2C, 1) == CUFFT_SUCCESS);
  REQUIRE(cufftExecC2C(plan, d, d, CUFFT_FORWARD) == CUFFT_SUCCESS);
  CHECK(d[1].x == Approx(0.0f).margin(1e-6));  // exp(-2 pi i / 4) = -i
  CHECK(d[1].y == Approx(-1.0f));
  CHECK(cufftExecC2C(plan, d, d, 0) == CUFFT_INVALID_VALUE);
  float* r = device(std::vector<float>(n, 2.5f));
  cuComplex* z = device(std::vector<cuComplex>(3, cuComplex{7, 7}));
  cufftHandle real;
  REQUIRE(cufftPlan1d(&real, n, CUFFT_R2C, 1) == CUFFT_SUCCESS);
  REQUIRE(cufftExecR2C(real, r, z) == CUFFT_SUCCESS);
  CHECK(z[0].x == 10.0f);
  CHECK(z[2].x == Approx(0.0f).margin(1e-6));
  cudaFree(d);
  cudaFree(r);
  cudaFree(z);
}

TEST_CASE("reference cuBLAS: gemm and gemv are column-major and honour each operation", "[reference]") {
  cublasHandle_t h = nullptr;
  REQUIRE(cublasCreate(&h) == CUBLAS_STATUS_SUCCESS);
  // A 2x3 = [1 2 3; 4 5 6], B 2x3 = [1 0 2; 0 1 1]: C = A B^T = [7 5; 16 11]. C starts as NaN,
  // which beta = 0 must not read.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double* A = device(std::vector<double>{1, 4, 2, 5, 3, 6});
  double* B = device(std::vector<double>{1, 0, 0, 1, 2, 1});
  double* C = device(std::vector<double>(4, nan));
  const double one = 1, zero = 0;
  REQUIRE(cublasDgemm(h, CUBLAS_OP_N, CUBLAS_OP_T, 2, 2, 3, &one, A, 2, B, 2, &zero, C, 2) == CUBLAS_STATUS_SUCCESS);
  CHECK(C[0] == 7);
  CHECK(C[1] == 16);
  CHECK(C[2] == 5);
  CHECK(C[3] == 11);
  // y = 2 A^T x, x = (1, -1): (-6, -6, -6).
  float* Af = device(std::vector<float>{1, 4, 2, 5, 3, 6});
  float* x = device(std::vector<float>{1, -1});
  float* y = device(std::vector<float>(3, 0.5f));
  const float two = 2, fzero = 0;
  REQUIRE(cublasSgemv(h, CUBLAS_OP_T, 2, 3, &two, Af, 2, x, 1, &fzero, y, 1) == CUBLAS_STATUS_SUCCESS);
  CHECK(y[0] == -6.0f);
  CHECK(y[2] == -6.0f);
  // Zgemm with CUBLAS_OP_C: (i)^H (i) = 1.
  cuDoubleComplex* Z = device(std::vector<cuDoubleComplex>{{0, 1}});
  cuDoubleComplex* W = device(std::vector<cuDoubleComplex>{{0, 0}});
  const cuDoubleComplex zone{1, 0}, zzero{0, 0};
  REQUIRE(cublasZgemm(h, CUBLAS_OP_C, CUBLAS_OP_N, 1, 1, 1, &zone, Z, 1, Z, 1, &zzero, W, 1) == CUBLAS_STATUS_SUCCESS);
  CHECK(W[0].x == 1.0);
  CHECK(W[0].y == 0.0);
  CHECK(cublasDgemm(h, CUBLAS_OP_N, CUBLAS_OP_N, 2, 2, 3, &one, A, 1, B, 3, &zero, C, 2) == CUBLAS_STATUS_INVALID_VALUE);
  cublasDestroy(h);
}

TEST_CASE("reference cuBLAS: level 1 indices, increments and scaled norms", "[reference]") {
  cublasHandle_t h = nullptr;
  REQUIRE(cublasCreate(&h) == CUBLAS_STATUS_SUCCESS);
  double* v = device(std::vector<double>{1, -7, 3, 7});
  int index = -1;
  REQUIRE(cublasIdamax(h, 4, v, 1, &index) == CUBLAS_STATUS_SUCCESS);
  CHECK(index == 2);  // 1-based, the first of two equal magnitudes
  double r = 0;
  // A negative increment walks from the end: x = (7, 3, -7, 1) against y = (1, -7, 3, 7).
  REQUIRE(cublasDdot(h, 4, v, -1, v, 1, &r) == CUBLAS_STATUS_SUCCESS);
  CHECK(r == 7 - 21 - 21 + 7);
  double* big = device(std::vector<double>{3e300, 4e300});
  REQUIRE(cublasDnrm2(h, 2, big, 1, &r) == CUBLAS_STATUS_SUCCESS);
  CHECK(r == Approx(5e300));
  cuComplex* c = device(std::vector<cuComplex>{{1, 2}, {3, -1}});
  cuComplex dc{};
  REQUIRE(cublasCdotc(h, 2, c, 1, c, 1, &dc) == CUBLAS_STATUS_SUCCESS);
  CHECK(dc.x == 15.0f);  // |1+2i|^2 + |3-i|^2
  CHECK(dc.y == 0.0f);
  std::vector<double> host(4, 1.0);
  CHECK(cublasDdot(h, 4, host.data(), 1, v, 1, &r) == CUBLAS_STATUS_EXECUTION_FAILED);
  cublasDestroy(h);
}

TEST_CASE("reference cuBLAS: trsm solves all four side/triangle cases", "[reference]") {
  cublasHandle_t h = nullptr;
  REQUIRE(cublasCreate(&h) == CUBLAS_STATUS_SUCCESS);
  // A = [2 1; 0 4] (upper; its lower triangle holds junk trsm must not read).
  const std::vector<double> a = {2, 99, 1, 4};
  const double alpha = 2;
  for (cublasSideMode_t side : {CUBLAS_SIDE_LEFT, CUBLAS_SIDE_RIGHT}) {
    for (cublasOperation_t op : {CUBLAS_OP_N, CUBLAS_OP_T}) {
      double* A = device(a);
      double* B = device(std::vector<double>{1, 2, 3, 4});  // [1 3; 2 4]
      REQUIRE(cublasDtrsm(h, side, CUBLAS_FILL_MODE_UPPER, op, CUBLAS_DIAG_NON_UNIT, 2, 2, &alpha, A, 2, B, 2) ==
              CUBLAS_STATUS_SUCCESS);
      // Multiply back: op(A) X (left) or X op(A) (right) must be 2 B.
      auto opa = [&](int i, int j) { return op == CUBLAS_OP_N ? (i <= j ? a[i + 2 * j] : 0.0) : (j <= i ? a[j + 2 * i] : 0.0); };
      const double b0[4] = {1, 2, 3, 4};
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          double s = 0;
          for (int k = 0; k < 2; ++k) s += side == CUBLAS_SIDE_LEFT ? opa(i, k) * B[k + 2 * j] : B[i + 2 * k] * opa(k, j);
          CHECK(s == Approx(2 * b0[i + 2 * j]));
        }
      }
      cudaFree(A);
      cudaFree(B);
    }
  }
  cublasDestroy(h);
}

TEST_CASE("reference cuSOLVER: LU solve, singular pivots, NaN input, QR", "[reference]") {
  cusolverDnHandle_t h = nullptr;
  REQUIRE(cusolverDnCreate(&h) == CUSOLVER_STATUS_SUCCESS);
  // [0 2; 1 1] x = (4, 3): x = (1, 2); the zero pivot forces a row swap.
  double* A = device(std::vector<double>{0, 1, 2, 1});
  double* b = device(std::vector<double>{4, 3});
  int* ipiv = device(std::vector<int>{0, 0});
  int* info = device(std::vector<int>{-99});
  double* work = device(std::vector<double>{0});
  int lwork = 0;
  REQUIRE(cusolverDnDgetrf_bufferSize(h, 2, 2, A, 2, &lwork) == CUSOLVER_STATUS_SUCCESS);
  CHECK(lwork >= 1);
  REQUIRE(cusolverDnDgetrf(h, 2, 2, A, 2, work, ipiv, info) == CUSOLVER_STATUS_SUCCESS);
  CHECK(*info == 0);
  CHECK(ipiv[0] == 2);  // 1-based, as LAPACK and cuSOLVER
  REQUIRE(cusolverDnDgetrs(h, CUBLAS_OP_N, 2, 1, A, 2, ipiv, b, 2, info) == CUSOLVER_STATUS_SUCCESS);
  CHECK(b[0] == Approx(1.0));
  CHECK(b[1] == Approx(2.0));
  double* S = device(std::vector<double>{1, 2, 2, 4});
  REQUIRE(cusolverDnDgetrf(h, 2, 2, S, 2, work, ipiv, info) == CUSOLVER_STATUS_SUCCESS);
  CHECK(*info == 2);  // U(2, 2) is exactly zero
  // cuSOLVER factors a NaN matrix like any other (LAPACKE's own check would answer -4).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double* N = device(std::vector<double>{nan, 1, 2, 1});
  REQUIRE(cusolverDnDgetrf(h, 2, 2, N, 2, work, ipiv, info) == CUSOLVER_STATUS_SUCCESS);
  CHECK(*info >= 0);
  // QR of [3; 4]: R = -5 or 5, and Q^T applied to A gives (R, 0).
  double* Q = device(std::vector<double>{3, 4});
  double* tau = device(std::vector<double>{0});
  REQUIRE(cusolverDnDgeqrf(h, 2, 1, Q, 2, tau, work, 1, info) == CUSOLVER_STATUS_SUCCESS);
  CHECK(std::fabs(Q[0]) == Approx(5.0));
  double* c = device(std::vector<double>{3, 4});
  REQUIRE(cusolverDnDormqr(h, CUBLAS_SIDE_LEFT, CUBLAS_OP_T, 2, 1, 1, Q, 2, tau, c, 2, work, 1, info) ==
          CUSOLVER_STATUS_SUCCESS);
  CHECK(c[0] == Approx(Q[0]));
  CHECK(c[1] == Approx(0.0).margin(1e-12));
  cusolverDnDestroy(h);
}

// MATLAB's ILP64 LAPACK calls (ptrdiff_t index arrays) through helper_runtime/include/lapacke.h's
// shim give what the 32-bit-index calls give.
TEST_CASE("reference LAPACKE: ptrdiff_t index arrays (MATLAB's ILP64 form) match the 32-bit calls", "[reference]") {
  const double a0[9] = {2, 1, 1, 4, -6, 0, -2, 7, 2};  // column-major 3 x 3
  double lu64[9], lu32[9];
  std::copy(a0, a0 + 9, lu64);
  std::copy(a0, a0 + 9, lu32);
  std::ptrdiff_t ipiv64[3] = {0, 0, 0};
  lapack_int ipiv32[3] = {0, 0, 0};
  const std::ptrdiff_t m = 3;
  CHECK(LAPACKE_dgetrf(LAPACK_COL_MAJOR, m, m, lu64, m, ipiv64) == 0);
  CHECK(LAPACKE_dgetrf(LAPACK_COL_MAJOR, 3, 3, lu32, 3, ipiv32) == 0);
  for (int i = 0; i < 3; ++i) CHECK(ipiv64[i] == ipiv32[i]);
  for (int i = 0; i < 9; ++i) CHECK(lu64[i] == lu32[i]);
  double b64[3] = {1, 2, 3}, b32[3] = {1, 2, 3};
  CHECK(LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', m, 1, lu64, m, ipiv64, b64, m) == 0);
  CHECK(LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', 3, 1, lu32, 3, ipiv32, b32, 3) == 0);
  for (int i = 0; i < 3; ++i) CHECK(b64[i] == b32[i]);
  // Pivoted QR as GPU Coder's mldivide calls it (layout 102 = column-major, jpvt zeroed: free).
  double qr64[9], qr32[9], tau64[3], tau32[3];
  std::copy(a0, a0 + 9, qr64);
  std::copy(a0, a0 + 9, qr32);
  std::ptrdiff_t jpvt64[3] = {0, 0, 0};
  lapack_int jpvt32[3] = {0, 0, 0};
  const std::ptrdiff_t info = LAPACKE_dgeqp3(102, m, m, qr64, m, &jpvt64[0], tau64);
  CHECK(info == 0);
  CHECK(LAPACKE_dgeqp3(102, 3, 3, qr32, 3, jpvt32, tau32) == 0);
  for (int i = 0; i < 3; ++i) CHECK(jpvt64[i] == jpvt32[i]);
  for (int i = 0; i < 9; ++i) CHECK(qr64[i] == qr32[i]);
  CHECK(jpvt64[0] >= 1);  // 1-based column indices came back
}
