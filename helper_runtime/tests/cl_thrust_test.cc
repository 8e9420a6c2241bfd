// GPU Coder's Thrust-backed scans (MWScanUtility.h) and sorts with index (MWSortWithIndexUtility.h)
// on a real OpenCL device, the scans against a host loop in
// index order: every element type family, forward and reverse, 1-D, along the first dimension and
// along another dimension (column- and row-major), an operand at an offset inside its allocation,
// and the error for an address outside any allocation. Integers must be identical; floating-point
// results too, since both sum each line in index order.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "MWScanUtility.h"
#include "MWSortWithIndexUtility.h"
#include "opencl_helper.h"

namespace {

// The host loop: lines (inner, len, outer) of a column-major layout, summed in index order.
template <class T>
std::vector<T> host_scan(std::vector<T> v, long inner, long len, long outer, bool rev) {
  for (long o = 0; o < outer; ++o)
    for (long i = 0; i < inner; ++i) {
      T acc = T(0);
      for (long k = 0; k < len; ++k) {
        const long at = o * len * inner + (rev ? len - 1 - k : k) * inner + i;
        acc += v[static_cast<std::size_t>(at)];
        v[static_cast<std::size_t>(at)] = acc;
      }
    }
  return v;
}

template <class T>
std::vector<T> values(std::size_t n) {
  std::vector<T> v(n);
  for (std::size_t k = 0; k < n; ++k)
    v[k] = static_cast<T>(std::is_floating_point<T>::value ? 0.1 * static_cast<double>(k % 97) - 3.3
                                                            : static_cast<double>(k % 13));
  return v;
}

// Runs `call` on a device copy of `in` placed `pad` elements into its allocation.
template <class T, class F>
std::vector<T> on_device(const std::vector<T>& in, std::size_t pad, F call) {
  T* d = nullptr;
  REQUIRE(cudaMalloc(&d, sizeof(T) * (in.size() + pad)) == cudaSuccess);
  REQUIRE(cudaMemcpy(d + pad, in.data(), sizeof(T) * in.size(), cudaMemcpyHostToDevice) == cudaSuccess);
  call(d + pad);
  std::vector<T> out(in.size());
  REQUIRE(cudaMemcpy(out.data(), d + pad, sizeof(T) * in.size(), cudaMemcpyDeviceToHost) == cudaSuccess);
  REQUIRE(cudaGetLastError() == cudaSuccess);
  cudaFree(d);
  return out;
}

template <class T>
void check_all_shapes() {
  const int dims[3] = {5, 7, 3};
  const std::size_t n = 5 * 7 * 3;
  const std::vector<T> in = values<T>(n);
  for (bool rev : {false, true}) {
    INFO("reverse " << rev);
    CHECK(on_device(in, 3, [&](T* d) { mwCallThrustScan1D(d, rev, static_cast<int>(n)); }) ==
          host_scan(in, 1, static_cast<long>(n), 1, rev));
    CHECK(on_device(in, 0, [&](T* d) { mwCallThrustScanNDEdge(d, 5, rev, static_cast<int>(n)); }) ==
          host_scan(in, 1, 5, 21, rev));
    // Along the second dimension: column-major lines of stride 5; row-major ones of stride 3.
    CHECK(on_device(in, 1, [&](T* d) { mwCallThrustScanNDOther(d, 3, dims, 1, rev, static_cast<int>(n), false); }) ==
          host_scan(in, 5, 7, 3, rev));
    CHECK(on_device(in, 1, [&](T* d) { mwCallThrustScanNDOther(d, 3, dims, 1, rev, static_cast<int>(n), true); }) ==
          host_scan(in, 3, 7, 5, rev));
    CHECK(on_device(in, 0, [&](T* d) { mwCallThrustScanNDOther(d, 3, dims, 2, rev, static_cast<int>(n), false); }) ==
          host_scan(in, 35, 3, 1, rev));
  }
}

}  // namespace

TEST_CASE("thrust scans: double, float and integers match the host loop exactly") {
  check_all_shapes<double>();
  check_all_shapes<float>();
  check_all_shapes<std::int32_t>();
  check_all_shapes<std::uint8_t>();
  check_all_shapes<std::int64_t>();
}

TEST_CASE("thrust scans: a long line, and Boost.Compute's scan for it where selected") {
  const std::vector<std::int64_t> in = values<std::int64_t>(300000);
  const std::vector<std::int64_t> want = host_scan(in, 1, 300000, 1, false);
  CHECK(on_device(in, 0, [&](std::int64_t* d) { mwCallThrustScan1D(d, false, 300000); }) == want);
  setenv("GC2CL_SCAN", "boost", 1);
  CHECK(on_device(in, 0, [&](std::int64_t* d) { mwCallThrustScan1D(d, false, 300000); }) == want);
  unsetenv("GC2CL_SCAN");
}

TEST_CASE("thrust scans: an address outside any allocation is an error, not a crash") {
  double host[4] = {1, 2, 3, 4};
  mwCallThrustScan1D(host, false, 4);
  CHECK(cudaGetLastError() == cudaErrorLaunchFailure);
  CHECK(host[3] == 4.0);  // untouched
}

namespace {

// MATLAB's [B, I] = sort(A, dim): each line by std::stable_sort with NaN last (ascending) or
// first (descending); I 1-based along the line.
template <class T>
void host_sort(std::vector<T>& v, std::vector<double>& ind, long inner, long len, long outer, bool desc) {
  ind.assign(v.size(), 0.0);
  for (long o = 0; o < outer; ++o)
    for (long i = 0; i < inner; ++i) {
      std::vector<long> order(static_cast<std::size_t>(len));
      for (long k = 0; k < len; ++k) order[static_cast<std::size_t>(k)] = k;
      auto at = [&](long k) { return v[static_cast<std::size_t>(o * len * inner + k * inner + i)]; };
      std::stable_sort(order.begin(), order.end(), [&](long a, long b) {
        const T x = at(a), y = at(b);
        const bool nx = x != x, ny = y != y;
        return desc ? (nx && !ny) || x > y : (!nx && ny) || x < y;
      });
      std::vector<T> keys;
      for (long k : order) keys.push_back(at(k));
      for (long k = 0; k < len; ++k) {
        v[static_cast<std::size_t>(o * len * inner + k * inner + i)] = keys[static_cast<std::size_t>(k)];
        ind[static_cast<std::size_t>(o * len * inner + k * inner + i)] = static_cast<double>(order[static_cast<std::size_t>(k)] + 1);
      }
    }
}

template <class T>
std::pair<std::vector<T>, std::vector<double>> device_sort(const std::vector<T>& in, int numDims,
                                                           const int* dims, int dim, char dir, bool row_major) {
  T* d = nullptr;
  double* di = nullptr;
  REQUIRE(cudaMalloc(&d, sizeof(T) * (in.size() + 2)) == cudaSuccess);
  REQUIRE(cudaMalloc(&di, sizeof(double) * in.size()) == cudaSuccess);
  REQUIRE(cudaMemcpy(d + 2, in.data(), sizeof(T) * in.size(), cudaMemcpyHostToDevice) == cudaSuccess);
  thrustSortImplWithIndex(d + 2, di, numDims, dims, dim, dir, row_major);
  std::pair<std::vector<T>, std::vector<double>> out{std::vector<T>(in.size()), std::vector<double>(in.size())};
  REQUIRE(cudaMemcpy(out.first.data(), d + 2, sizeof(T) * in.size(), cudaMemcpyDeviceToHost) == cudaSuccess);
  REQUIRE(cudaMemcpy(out.second.data(), di, sizeof(double) * in.size(), cudaMemcpyDeviceToHost) == cudaSuccess);
  REQUIRE(cudaGetLastError() == cudaSuccess);
  cudaFree(d);
  cudaFree(di);
  return out;
}

// Bitwise equality, NaN included.
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(T) * a.size()) == 0;
}

}  // namespace

TEST_CASE("thrust sort with index: MATLAB's order, stable, along every dimension") {
  // Both strategies: Boost.Compute's sort and the host round trip (the default on a CPU device).
  const char* strategy = GENERATE("boost", "host");
  setenv("GC2CL_SORT", strategy, 1);
  INFO("GC2CL_SORT=" << strategy);
  const int dims[3] = {6, 5, 4};
  std::vector<double> in(120);
  for (std::size_t k = 0; k < in.size(); ++k) in[k] = static_cast<double>((k * 7) % 11) - 4.0;  // ties
  in[3] = std::nan("");
  in[40] = std::nan("");
  in[41] = -0.0;
  for (char dir : {'a', 'd'}) {
    for (int dim : {1, 2, 3}) {
      INFO("dir " << dir << " dim " << dim);
      const long inner = dim == 1 ? 1 : dim == 2 ? 6 : 30;
      const long len = dims[dim - 1];
      std::vector<double> want = in, ind;
      host_sort(want, ind, inner, len, 120 / (inner * len), dir == 'd');
      const auto got = device_sort(in, 3, dims, dim, dir, false);
      CHECK(same_bits(got.first, want));
      CHECK(got.second == ind);
    }
  }
  // Row-major, along the last dimension: contiguous lines.
  std::vector<double> want = in, ind;
  host_sort(want, ind, 1, 4, 30, false);
  const auto got = device_sort(in, 3, dims, 3, 'a', true);
  CHECK(same_bits(got.first, want));
  CHECK(got.second == ind);
}

TEST_CASE("thrust sort with index: integers and a vector; a singleton dimension leaves the keys") {
  const char* strategy = GENERATE("boost", "host");
  setenv("GC2CL_SORT", strategy, 1);
  INFO("GC2CL_SORT=" << strategy);
  std::vector<std::int32_t> in(1000);
  for (std::size_t k = 0; k < in.size(); ++k) in[k] = static_cast<std::int32_t>((k * 37) % 101) - 50;
  const int dims[2] = {1, 1000};
  std::vector<std::int32_t> want = in;
  std::vector<double> ind;
  host_sort(want, ind, 1, 1000, 1, true);
  const auto got = device_sort(in, 2, dims, 2, 'd', false);
  CHECK(got.first == want);
  CHECK(got.second == ind);
  const auto same = device_sort(in, 2, dims, 1, 'a', false);  // dims[0] == 1
  CHECK(same.first == in);
  CHECK(same.second == std::vector<double>(1000, 1.0));
}
