// GPU Coder's Thrust-backed scans (MWScanUtility.h) on a real OpenCL device against a host loop in
// index order: every element type family, forward and reverse, 1-D, along the first dimension and
// along another dimension (column- and row-major), an operand at an offset inside its allocation,
// and the error for an address outside any allocation. Integers must be identical; floating-point
// results too, since both sum each line in index order.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "MWScanUtility.h"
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
