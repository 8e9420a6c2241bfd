// cuFFT over clFFT against a naive DFT (long double): all six transforms, odd and composite sizes,
// forward and the unnormalised inverse, batched, strided (inembed) layouts, 2-D and 3-D plans,
// in-place and out-of-place, operands at an unaligned offset (staged) and at an aligned one
// (sub-buffer), and the plan-handle rules.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "MWCUFFTPlanManager.hpp"
#include "cufft.h"
#include "library_test_util.h"
#include "test_env.h"

namespace {
using cf = std::complex<float>;
using cd = std::complex<double>;
using cl = std::complex<long double>;

// DFT of a dense row-major array with dimensions dims (cuFFT order, dims[0] slowest), one batch.
std::vector<cl> dft(const std::vector<cl>& x, const std::vector<int>& dims, int sign) {
  std::vector<cl> cur = x;
  size_t inner = 1;
  for (int d = static_cast<int>(dims.size()) - 1; d >= 0; --d) {  // one dimension at a time
    const size_t n = static_cast<size_t>(dims[d]);
    const size_t outer = cur.size() / (n * inner);
    std::vector<cl> next(cur.size());
    const long double pi = 3.14159265358979323846264338327950288L;
    for (size_t o = 0; o < outer; ++o)
      for (size_t i = 0; i < inner; ++i)
        for (size_t k = 0; k < n; ++k) {
          cl s = 0;
          for (size_t j = 0; j < n; ++j) {
            const long double a = sign * 2 * pi * static_cast<long double>((j * k) % n) / n;
            s += cur[(o * n + j) * inner + i] * cl(std::cos(a), std::sin(a));
          }
          next[(o * n + k) * inner + i] = s;
        }
    cur = next;
    inner *= n;
  }
  return cur;
}

template <class C> std::vector<cl> widen(const std::vector<C>& v) {
  std::vector<cl> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = cl(v[i].real(), v[i].imag());
  return out;
}
template <class C> std::vector<C> narrow(const std::vector<cl>& v) {
  std::vector<C> out(v.size());
  for (size_t i = 0; i < v.size(); ++i)
    out[i] = C(static_cast<typename C::value_type>(v[i].real()), static_cast<typename C::value_type>(v[i].imag()));
  return out;
}

template <class C> cufftResult exec_c2c(cufftHandle p, C* in, C* out, int dir) {
  if constexpr (std::is_same_v<C, cf>)
    return cufftExecC2C(p, reinterpret_cast<cufftComplex*>(in), reinterpret_cast<cufftComplex*>(out), dir);
  else
    return cufftExecZ2Z(p, reinterpret_cast<cufftDoubleComplex*>(in), reinterpret_cast<cufftDoubleComplex*>(out), dir);
}
template <class C> constexpr cufftType c2c_type() { return std::is_same_v<C, cf> ? CUFFT_C2C : CUFFT_Z2Z; }

// Batched complex transforms of shape dims, packed layout, out-of-place and in-place.
template <class C> void c2c_packed(const std::vector<int>& dims, int batch, int dir, size_t offset) {
  size_t per = 1;
  for (int d : dims) per *= static_cast<size_t>(d);
  const auto x = random_vector<C>(per * batch, 31);
  const auto wide = widen(x);
  std::vector<cl> want;
  for (int b = 0; b < batch; ++b) {
    const auto one = dft(std::vector<cl>(wide.begin() + b * per, wide.begin() + (b + 1) * per), dims, dir);
    want.insert(want.end(), one.begin(), one.end());
  }
  cufftHandle plan = 0;
  std::vector<int> n = dims;
  REQUIRE(cufftPlanMany(&plan, static_cast<int>(n.size()), n.data(), nullptr, 1, 0, nullptr, 1, 0, c2c_type<C>(),
                        batch) == CUFFT_SUCCESS);
  DeviceArray<C> din(x.size(), offset), dout(x.size(), offset);
  REQUIRE((din.upload(x)));
  INFO("dims " << dims.size() << " batch " << batch << " dir " << dir << " offset " << offset);
  REQUIRE(exec_c2c<C>(plan, din.get(), dout.get(), dir) == CUFFT_SUCCESS);
  CHECK(relative_error(dout.download(), narrow<C>(want)) <= tolerance<C>());
  CHECK(din.download() == x);  // out-of-place C2C leaves its input alone
  REQUIRE(exec_c2c<C>(plan, din.get(), din.get(), dir) == CUFFT_SUCCESS);  // in place
  CHECK(relative_error(din.download(), narrow<C>(want)) <= tolerance<C>());
  CHECK(cufftDestroy(plan) == CUFFT_SUCCESS);
}

template <class C> void c2c_suite() {
  c2c_packed<C>({12}, 1, CUFFT_FORWARD, 3);   // unaligned offset: staged
  c2c_packed<C>({7}, 3, CUFFT_INVERSE, 3);    // odd size, batched, unnormalised inverse
  c2c_packed<C>({15}, 2, CUFFT_FORWARD, 32);  // 32 elements = 256 or 512 bytes: a sub-buffer
  c2c_packed<C>({4, 6}, 1, CUFFT_FORWARD, 0);
  c2c_packed<C>({2, 3, 5}, 2, CUFFT_INVERSE, 0);
}
}  // namespace

TEST_CASE("cufftExecC2C / Z2Z: packed layouts, 1-D to 3-D, batched, in and out of place", "[cl][fft]") {
  ScopedEnv env({});
  c2c_suite<cf>();
  c2c_suite<cd>();
}

namespace {
// GPU Coder's row transforms: n = cols, istride = rows, idist = 1, batch = rows, on a column-major
// rows x cols matrix (acquireCUFFTPlan(1, &n, &n, rows, 1, type, rows)).
template <class C> void c2c_strided_rows(int rows = 3, int cols = 10) {
  const auto x = random_vector<C>(static_cast<size_t>(rows) * cols, 32);
  std::vector<C> want(x.size());
  for (int r = 0; r < rows; ++r) {
    std::vector<cl> row(cols);
    for (int c = 0; c < cols; ++c) row[c] = widen(x)[r + c * rows];
    const auto f = dft(row, {cols}, CUFFT_FORWARD);
    for (int c = 0; c < cols; ++c) want[r + c * rows] = narrow<C>({f[c]})[0];
  }
  int n = cols;
  const cufftHandle plan = acquireCUFFTPlan(1, &n, &n, rows, 1, c2c_type<C>(), rows);
  REQUIRE(plan != 0);
  CHECK(acquireCUFFTPlan(1, &n, &n, rows, 1, c2c_type<C>(), rows) == plan);  // cached
  DeviceArray<C> d(x.size());
  REQUIRE(d.upload(x));
  REQUIRE(exec_c2c<C>(plan, d.get(), d.get(), CUFFT_FORWARD) == CUFFT_SUCCESS);
  CHECK(relative_error(d.download(), want) <= tolerance<C>());
  // The older acquireCUFFTPlan(nelem, type, batch, idist): the columns, a packed batch.
  std::vector<C> want_cols(x.size());
  for (int c = 0; c < cols; ++c) {
    const auto wide = widen(std::vector<C>(x.begin() + c * rows, x.begin() + (c + 1) * rows));
    const auto f = narrow<C>(dft(wide, {rows}, CUFFT_FORWARD));
    std::copy(f.begin(), f.end(), want_cols.begin() + c * rows);
  }
  const cufftHandle col_plan = acquireCUFFTPlan(rows, c2c_type<C>(), cols, rows);
  REQUIRE(col_plan != 0);
  CHECK(col_plan != plan);
  REQUIRE(d.upload(x));
  REQUIRE(exec_c2c<C>(col_plan, d.get(), d.get(), CUFFT_FORWARD) == CUFFT_SUCCESS);
  CHECK(relative_error(d.download(), want_cols) <= tolerance<C>());
}

template <class R> void real_round_trip() {
  using C = std::complex<R>;
  const int n = 10, batch = 2, half = n / 2 + 1;
  const auto x = random_vector<R>(static_cast<size_t>(n) * batch, 33);
  std::vector<C> want;
  for (int b = 0; b < batch; ++b) {
    std::vector<cl> row(n);
    for (int i = 0; i < n; ++i) row[i] = x[b * n + i];
    const auto f = dft(row, {n}, CUFFT_FORWARD);
    for (int k = 0; k < half; ++k) want.push_back(narrow<C>({f[k]})[0]);
  }
  cufftHandle fwd = 0, inv = 0;
  const bool dbl = std::is_same_v<R, double>;
  REQUIRE(cufftPlan1d(&fwd, n, dbl ? CUFFT_D2Z : CUFFT_R2C, batch) == CUFFT_SUCCESS);
  REQUIRE(cufftPlan1d(&inv, n, dbl ? CUFFT_Z2D : CUFFT_C2R, batch) == CUFFT_SUCCESS);
  DeviceArray<R> dx(x.size()), dback(x.size());
  DeviceArray<C> dspec(want.size());
  REQUIRE(dx.upload(x));
  if constexpr (dbl) {
    REQUIRE(cufftExecD2Z(fwd, dx.get(), reinterpret_cast<cufftDoubleComplex*>(dspec.get())) == CUFFT_SUCCESS);
    CHECK(relative_error(dspec.download(), want) <= tolerance<C>());
    REQUIRE(cufftExecZ2D(inv, reinterpret_cast<cufftDoubleComplex*>(dspec.get()), dback.get()) == CUFFT_SUCCESS);
  } else {
    REQUIRE(cufftExecR2C(fwd, dx.get(), reinterpret_cast<cufftComplex*>(dspec.get())) == CUFFT_SUCCESS);
    CHECK(relative_error(dspec.download(), want) <= tolerance<C>());
    REQUIRE(cufftExecC2R(inv, reinterpret_cast<cufftComplex*>(dspec.get()), dback.get()) == CUFFT_SUCCESS);
  }
  // Unnormalised, like cuFFT: the round trip gives n * x.
  std::vector<R> scaled = x;
  for (auto& v : scaled) v *= n;
  CHECK(relative_error(dback.download(), scaled) <= tolerance<C>());
  cufftDestroy(fwd);
  cufftDestroy(inv);
}
// In place, cuFFT's packed real layout pads each real row to 2 (n / 2 + 1) elements, so that the
// n / 2 + 1 complex outputs fit where the row was.
template <class R> void real_in_place() {
  using C = std::complex<R>;
  const int n = 10, batch = 3, half = n / 2 + 1, padded = 2 * half;
  const auto x = random_vector<R>(static_cast<size_t>(n) * batch, 34);
  std::vector<R> rows(static_cast<size_t>(padded) * batch, R(0));
  std::vector<C> want;
  for (int b = 0; b < batch; ++b) {
    std::vector<cl> row(n);
    for (int i = 0; i < n; ++i) rows[b * padded + i] = x[b * n + i], row[i] = x[b * n + i];
    const auto f = dft(row, {n}, CUFFT_FORWARD);
    for (int k = 0; k < half; ++k) want.push_back(narrow<C>({f[k]})[0]);
  }
  const bool dbl = std::is_same_v<R, double>;
  cufftHandle fwd = 0, inv = 0;
  REQUIRE(cufftPlan1d(&fwd, n, dbl ? CUFFT_D2Z : CUFFT_R2C, batch) == CUFFT_SUCCESS);
  REQUIRE(cufftPlan1d(&inv, n, dbl ? CUFFT_Z2D : CUFFT_C2R, batch) == CUFFT_SUCCESS);
  DeviceArray<R> d(rows.size());
  REQUIRE(d.upload(rows));
  auto* spec = reinterpret_cast<std::conditional_t<dbl, cufftDoubleComplex, cufftComplex>*>(d.get());
  if constexpr (dbl)
    REQUIRE(cufftExecD2Z(fwd, d.get(), spec) == CUFFT_SUCCESS);
  else
    REQUIRE(cufftExecR2C(fwd, d.get(), spec) == CUFFT_SUCCESS);
  const auto raw = d.download();
  std::vector<C> got(want.size());
  for (size_t i = 0; i < got.size(); ++i) got[i] = C(raw[2 * i], raw[2 * i + 1]);
  CHECK(relative_error(got, want) <= tolerance<C>());
  if constexpr (dbl)
    REQUIRE(cufftExecZ2D(inv, spec, d.get()) == CUFFT_SUCCESS);
  else
    REQUIRE(cufftExecC2R(inv, spec, d.get()) == CUFFT_SUCCESS);
  const auto back = d.download();
  std::vector<R> got_rows, want_rows;
  for (int b = 0; b < batch; ++b)
    for (int i = 0; i < n; ++i) got_rows.push_back(back[b * padded + i]), want_rows.push_back(n * x[b * n + i]);
  CHECK(relative_error(got_rows, want_rows) <= tolerance<C>());
  cufftDestroy(fwd);
  cufftDestroy(inv);
}
}  // namespace

TEST_CASE("cuFFT in-place real transforms use cuFFT's padded rows", "[cl][fft]") {
  ScopedEnv env({});
  real_in_place<float>();
  real_in_place<double>();
}

TEST_CASE("cuFFT strided row transforms (acquireCUFFTPlan) and real transforms R2C/C2R, D2Z/Z2D", "[cl][fft]") {
  ScopedEnv env({});
  c2c_strided_rows<cf>();
  c2c_strided_rows<cd>();
  // The shape of a wavelet transform's inverse (corpus 26's wt): many rows, a length of 5 x 11.
  c2c_strided_rows<cf>(110, 55);
  real_round_trip<float>();
  real_round_trip<double>();
}

TEST_CASE("cuFFT plan handles: destroyed or mismatched plans, bad sizes", "[cl][fft]") {
  ScopedEnv env({});
  cufftHandle plan = 0;
  REQUIRE(cufftPlan1d(&plan, 8, CUFFT_Z2Z, 1) == CUFFT_SUCCESS);
  DeviceArray<cd> d(8);
  DeviceArray<float> r(8);
  CHECK(cufftExecC2C(plan, reinterpret_cast<cufftComplex*>(d.get()), reinterpret_cast<cufftComplex*>(d.get()),
                     CUFFT_FORWARD) == CUFFT_INVALID_TYPE);
  CHECK(cufftDestroy(plan) == CUFFT_SUCCESS);
  CHECK(cufftExecZ2Z(plan, reinterpret_cast<cufftDoubleComplex*>(d.get()),
                     reinterpret_cast<cufftDoubleComplex*>(d.get()), CUFFT_FORWARD) == CUFFT_INVALID_PLAN);
  CHECK(cufftDestroy(plan) == CUFFT_INVALID_PLAN);
  CHECK(cufftPlan1d(&plan, 0, CUFFT_C2C, 1) == CUFFT_INVALID_SIZE);
  REQUIRE(cufftPlan1d(&plan, 16, CUFFT_R2C, 1) == CUFFT_SUCCESS);  // input needs 16 floats: r has 8 (+ slack 5)
  DeviceArray<cf> spec(9);
  CHECK(cufftExecR2C(plan, r.get(), reinterpret_cast<cufftComplex*>(spec.get())) == CUFFT_INVALID_VALUE);
}

TEST_CASE("cuFFT keeps stream order with two sub-device queues", "[cl][fft][clusters]") {
  ScopedEnv env({{"GC2CL_CLUSTERS", "2"}});
  c2c_packed<cd>({9}, 2, CUFFT_FORWARD, 0);
}
