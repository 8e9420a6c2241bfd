// Runs the translated reduce() — GPU Coder's workGroupReduction/threadGroupReduction over double,
// int and unsigned int, with __ballot_sync masks — on an OpenCL device, against a CPU model of
// CUDA's execution: 32-lane warps over consecutive thread ids, the shuffle tree's exact combine
// order, partial last warps and blocks. The double sums are per block (used by thread 0 only), so
// they must match bit for bit; int sums and unsigned maxima go through atomics and must match
// exactly. Sizes 1, 31, 33, 1000, 4097 with blocks of 32, 96, 100 (not a multiple of 32) and 512.
// Exit 77 without OpenCL.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include "opencl_helper.h"
#include "rtwtypes.h"

void reduce(const real_T x_data[], const int32_T x_size[1], const int32_T y_data[],
            uint32_T block, real_T partial[4097], int32_T* total, uint32_T* largest);

namespace {

// threadGroupReduction on one warp: lanes[i] is lane i's value, `active` = __popc(mask). Each
// round every lane reads its partner's value from before the round (a shuffle), then combines.
template <typename T>
T warp_tree(std::vector<T> lanes, unsigned active, const std::function<T(T, T)>& combine) {
  unsigned offset = (active + 1U) / 2U;
  while (active > 1U) {
    const std::vector<T> before = lanes;
    for (unsigned lane = 0; lane < lanes.size(); ++lane)
      if (lane + offset < active) lanes[lane] = combine(before[lane], before[lane + offset]);
    active = offset;
    offset = (offset + 1U) / 2U;
  }
  return lanes[0];
}

// workGroupReduction of block `b`: values[t] is thread t's value after the grid-stride loop.
template <typename T>
T block_tree(const std::vector<T>& values, unsigned block, unsigned n, unsigned b,
             unsigned blocks, const std::function<T(T, T)>& combine) {
  const unsigned warps = (block + 31U) / 32U;
  std::vector<T> partials(32, T{});
  for (unsigned w = 0; w < warps; ++w) {
    std::vector<T> lanes;
    unsigned active = 0;
    for (unsigned l = 0; l < 32U && w * 32U + l < block; ++l) {
      lanes.push_back(values[w * 32U + l]);
      if (b * block + w * 32U + l < n) ++active;  // __ballot_sync(MAX, threadId < n)
    }
    partials[w] = warp_tree(lanes, active, combine);
  }
  unsigned active_threads = block;
  if (b == blocks - 1U && n % block > 0U) active_threads = n % block;
  const unsigned active_warps = (active_threads + 31U) / 32U;
  std::vector<T> lanes(partials.begin(), partials.begin() + std::min(32U, block));
  return warp_tree(lanes, std::min(active_warps, std::min(32U, block)), combine);
}

template <typename T>
std::vector<T> thread_values(const std::vector<T>& x, unsigned block, unsigned b, unsigned blocks,
                             const std::function<T(T, T)>& combine, T init) {
  const unsigned n = static_cast<unsigned>(x.size());
  const unsigned stride = block * blocks;
  std::vector<T> v(block, init);
  for (unsigned t = 0; t < block; ++t) {
    const unsigned id = b * block + t;
    if (id < n) v[t] = x[id];
    for (unsigned i = id + stride; i < n; i += stride) v[t] = combine(v[t], x[i]);
  }
  return v;
}

}  // namespace

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  std::uint64_t seed = 0x9E3779B97F4A7C15ULL;
  auto next = [&seed] {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return seed >> 11;
  };
  int failures = 0;
  for (unsigned n : {1U, 31U, 33U, 1000U, 4097U}) {
    std::vector<real_T> x(n);
    std::vector<int32_T> y(n);
    for (unsigned i = 0; i < n; ++i) {
      // Magnitudes from 1e-8 to 1e8: a different combine order changes the rounded sum.
      const double mantissa = static_cast<double>(next() % 1000003) / 1000003.0 - 0.5;
      x[i] = mantissa * (i % 7 == 0 ? 1e8 : (i % 3 == 0 ? 1e-8 : 1.0));
      y[i] = static_cast<int32_T>(next() % 20001) - 10000;
    }
    for (unsigned block : {32U, 96U, 100U, 512U}) {
      const unsigned blocks = (n + block - 1U) / block;
      std::vector<real_T> partial(4097, -7.0);
      int32_T total = 5;
      uint32_T largest = 3U;
      const int32_T size[1] = {static_cast<int32_T>(n)};
      reduce(x.data(), size, y.data(), block, partial.data(), &total, &largest);
      const cudaError_t err = cudaGetLastError();
      const std::function<real_T(real_T, real_T)> add = [](real_T a, real_T b) { return a + b; };
      const std::function<int32_T(int32_T, int32_T)> iadd = [](int32_T a, int32_T b) { return a + b; };
      const std::function<uint32_T(uint32_T, uint32_T)> umax = [](uint32_T a, uint32_T b) {
        return a >= b ? a : b;
      };
      std::vector<uint32_T> yu(y.begin(), y.end());
      int32_T want_total = 5;
      uint32_T want_largest = 3U;
      int bad_blocks = 0;
      for (unsigned b = 0; b < blocks; ++b) {
        const real_T want = block_tree(thread_values(x, block, b, blocks, add, 0.0), block, n, b,
                                       blocks, add);
        if (std::memcmp(&want, &partial[b], sizeof want) != 0) {
          if (bad_blocks++ == 0)
            std::printf("  n %u block %u: block %u sum %.17g, CUDA's tree gives %.17g\n", n, block,
                        b, partial[b], want);
        }
        want_total += block_tree(thread_values(y, block, b, blocks, iadd, 0), block, n, b, blocks, iadd);
        want_largest = umax(want_largest, block_tree(thread_values(yu, block, b, blocks, umax, 0U),
                                                     block, n, b, blocks, umax));
      }
      const bool ok = err == cudaSuccess && bad_blocks == 0 && total == want_total &&
                      largest == want_largest;
      std::printf("n %4u block %3u: %u blocks, %d wrong sums; int sum %d (want %d); max %u (want %u)%s%s\n",
                  n, block, blocks, bad_blocks, total, want_total, largest, want_largest,
                  err == cudaSuccess ? "" : "; error ", err == cudaSuccess ? "" : cudaGetErrorName(err));
      if (!ok) ++failures;
    }
  }
  std::printf("warp_reduction: %d of 20 configurations wrong\n", failures);
  return failures == 0 ? 0 : 1;
}
