// The CPU reference's launch semantics, on kernels written as the cuda-cpu-reference ruleset leaves
// them (`__shared__` already `static`, cooperative kernels marked): barriers order the block's
// threads, warp shuffles exchange lanes, blocks are independent, the run is deterministic and a
// 1,000-thread block with barriers sums exactly.
#include "cuda_reference.h"
#include "MWCudaDimUtility.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <vector>

namespace {

// Reverses each block's slice through shared memory: wrong without the barrier, since thread t
// reads the element thread n-1-t wrote.
__global__ void reverse_blocks(const double* in, double* out, int n) {
  static double tile[1000];
  const int t = static_cast<int>(threadIdx.x);
  const int base = static_cast<int>(blockIdx.x * blockDim.x);
  if (base + t < n) tile[t] = in[base + t];
  __syncthreads();
  const int from = static_cast<int>(blockDim.x) - 1 - t;
  if (base + t < n && base + from < n) out[base + t] = tile[from] * 2.0;
}
GC2CL_REF_COOPERATIVE(reverse_blocks)

// A tree sum over 1,000 threads: ten barriers per block.
__global__ void block_sum(const double* in, double* sums) {
  static double part[1024];
  const unsigned t = threadIdx.x;
  part[t] = t < blockDim.x ? in[blockIdx.x * blockDim.x + t] : 0.0;
  if (t + blockDim.x < 1024U) part[t + blockDim.x] = 0.0;
  __syncthreads();
  for (unsigned stride = 512U; stride > 0U; stride >>= 1U) {
    if (t < stride) part[t] += part[t + stride];
    __syncthreads();
  }
  if (t == 0U) sums[blockIdx.x] = part[0];
}
GC2CL_REF_COOPERATIVE(block_sum)

// A warp reduction with shuffles, the shape of GPU Coder's threadGroupReduction.
__global__ void warp_sum(const int* in, int* out) {
  int v = in[mwGetGlobalThreadIndex()];
  for (unsigned d = 16U; d > 0U; d >>= 1U) v += __shfl_down_sync(0xffffffffu, v, d);
  if (threadIdx.x % 32U == 0U) out[mwGetGlobalThreadIndex() / 32U] = v;
}
GC2CL_REF_COOPERATIVE(warp_sum)

// No barrier: runs as a plain loop over the threads.
__global__ void scale(double* x, double f, int n) {
  const unsigned long long i = mwGetGlobalThreadIndex();
  if (i < static_cast<unsigned long long>(n)) x[i] *= f;
}

__global__ void needs_barrier_unmarked() { __syncthreads(); }

// Overloads: the launch resolves them by the arguments, as CUDA does.
__global__ void fill(double* x, double v) { x[threadIdx.x] = v; }
__global__ void fill(int* x, int v) { x[threadIdx.x] = v + 1; }

// Kernel arguments must be device memory, as on CUDA.
template <class T>
struct DeviceVector {
  T* p = nullptr;
  std::size_t n = 0;
  explicit DeviceVector(std::size_t count, T value = T()) : n(count) {
    cudaMalloc(&p, n * sizeof(T));
    std::fill(p, p + n, value);
  }
  DeviceVector(const DeviceVector&) = delete;
  DeviceVector& operator=(const DeviceVector&) = delete;
  ~DeviceVector() { cudaFree(p); }
  T* data() { return p; }
  T* begin() { return p; }
  T* end() { return p + n; }
  std::size_t size() const { return n; }
  T& operator[](std::size_t i) { return p[i]; }
};

}  // namespace

TEST_CASE("reference: overloaded kernels resolve by their arguments", "[reference]") {
  DeviceVector<double> d(4, 0.0);
  DeviceVector<int> i(4, 0);
  gc2cl_ref::launch("fill", [](auto... a) { fill(a...); }, dim3(1U), dim3(4U))(d.data(), 2.5);
  gc2cl_ref::launch("fill", [](auto... a) { fill(a...); }, dim3(1U), dim3(4U))(i.data(), 2);
  CHECK(d[3] == 2.5);
  CHECK(i[3] == 3);
}

TEST_CASE("reference: a barrier orders the block's threads", "[reference]") {
  const int n = 2500;
  DeviceVector<double> in(n), out(n, -1.0);
  std::iota(in.begin(), in.end(), 0.0);
  gc2cl_ref::launch("reverse_blocks", [](auto... a) { reverse_blocks(a...); }, dim3(3U), dim3(1000U))(in.data(), out.data(), n);
  REQUIRE(cudaGetLastError() == cudaSuccess);
  for (int b = 0; b < 2; ++b) {
    for (int t = 0; t < 1000; ++t) CHECK(out[b * 1000 + t] == 2.0 * in[b * 1000 + 999 - t]);
  }
}

TEST_CASE("reference: a 1,000-thread tree sum with barriers is exact", "[reference]") {
  const unsigned blocks = 8U, threads = 1000U;
  DeviceVector<double> in(blocks * threads), sums(blocks, 0.0);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<double>(i % 97U);
  gc2cl_ref::launch("block_sum", [](auto... a) { block_sum(a...); }, dim3(blocks), dim3(threads))(in.data(), sums.data());
  for (unsigned b = 0; b < blocks; ++b) {
    double expect = 0.0;
    for (unsigned t = 0; t < threads; ++t) expect += in[b * threads + t];
    CHECK(sums[b] == expect);
  }
  // Its speed is measured, not asserted (a timed test fails on a busy machine): 8 blocks x 1,000
  // fibers x 11 barriers took 0.25-0.29 s in Release on the shared 2-core machine at load 1.6 and
  // up to 0.95 s at load 5.
}

TEST_CASE("reference: warp shuffles exchange lanes", "[reference]") {
  DeviceVector<int> in(128), out(4, 0);
  std::iota(in.begin(), in.end(), 1);
  gc2cl_ref::launch("warp_sum", [](auto... a) { warp_sum(a...); }, dim3(2U), dim3(64U))(in.data(), out.data());
  for (int w = 0; w < 4; ++w) CHECK(out[w] == 32 * (32 * w + 1) + 31 * 32 / 2);
}

TEST_CASE("reference: a kernel without barriers runs every thread once", "[reference]") {
  DeviceVector<double> x(1000, 1.5);
  gc2cl_ref::launch("scale", [](auto... a) { scale(a...); }, dim3(4U), dim3(256U))(x.data(), 2.0, 1000);
  for (double v : x) CHECK(v == 3.0);
}

TEST_CASE("reference: CUDA's launch checks set the last error", "[reference]") {
  DeviceVector<double> x(1, 1.0);
  gc2cl_ref::launch("scale", [](auto... a) { scale(a...); }, dim3(1U), dim3(2048U))(x.data(), 2.0, 1);
  CHECK(cudaGetLastError() == cudaErrorInvalidConfiguration);
  CHECK(x[0] == 1.0);
  CHECK(cudaGetLastError() == cudaSuccess);
}

TEST_CASE("reference: runs are deterministic", "[reference]") {
  DeviceVector<double> in(3000), first(3), second(3);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = 1.0 / static_cast<double>(i + 1);
  gc2cl_ref::launch("block_sum", [](auto... a) { block_sum(a...); }, dim3(3U), dim3(1000U))(in.data(), first.data());
  gc2cl_ref::launch("block_sum", [](auto... a) { block_sum(a...); }, dim3(3U), dim3(1000U))(in.data(), second.data());
  CHECK(std::memcmp(first.data(), second.data(), sizeof(double) * 3) == 0);
}

TEST_CASE("reference: a barrier in an unmarked kernel fails loudly", "[reference]") {
  // Exit code 70 with an explanation; checked by CTest (reference:unmarked-barrier-fails).
  if (std::getenv("GC2CL_REF_TEST_UNMARKED") == nullptr) return;
  gc2cl_ref::launch("needs_barrier_unmarked", [](auto... a) { needs_barrier_unmarked(a...); }, dim3(1U), dim3(2U))();
}

TEST_CASE("reference: a host pointer as a kernel argument fails loudly", "[reference]") {
  // Exit code 70 naming the kernel and the argument; checked by CTest (reference:host-pointer-fails).
  if (std::getenv("GC2CL_REF_TEST_HOST_POINTER") == nullptr) return;
  std::vector<double> host(4, 1.0);
  gc2cl_ref::launch("scale", [](auto... a) { scale(a...); }, dim3(1U), dim3(4U))(host.data(), 2.0, 4);
}
