// Runs the translated prims() — __shfl_xor_sync (a butterfly sum in a loop), __shfl_sync,
// __shfl_up_sync (a warp prefix sum), __shfl_down_sync with width 8, __syncwarp, __any_sync,
// __all_sync and __activemask, called directly by a kernel — on an OpenCL device, against a CPU
// model of CUDA's 32-lane warps. Exact comparison (each lane's float additions happen in the same
// order as CUDA's). A shuffle from a lane that does not exist is undefined in CUDA, so shuffle
// results are compared for blocks that are multiples of 32 (32, 96, 512); the votes and
// __activemask also with blocks of 100 (a partial last warp), all with partial last blocks.
// Sizes 1, 31, 33, 1000, 4097. Exit 77 without OpenCL.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "opencl_helper.h"
#include "rtwtypes.h"

void prims(const real32_T x[], const int32_T y[], const real_T z[], int32_T n, uint32_T block,
           real32_T sum[], int32_T bcast[], int32_T scan[], real_T seg[], uint32_T vote[],
           uint32_T active[]);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  int failures = 0, runs = 0;
  for (int n : {1, 31, 33, 1000, 4097}) {
    std::vector<real32_T> x(n);
    std::vector<int32_T> y(n);
    std::vector<real_T> z(n);
    for (int i = 0; i < n; ++i) {
      x[i] = static_cast<real32_T>((i * 37) % 101) * 0.37F - 9.0F;
      y[i] = (i * 13) % 29 - 7;
      z[i] = 0.1 * i;
    }
    for (unsigned block : {32U, 96U, 100U, 512U}) {
      const bool full_warps = block % 32U == 0U;
      const unsigned blocks = (static_cast<unsigned>(n) + block - 1U) / block;
      std::vector<real32_T> sum(n);
      std::vector<int32_T> bcast(n), scan(n);
      std::vector<real_T> seg(n);
      std::vector<uint32_T> vote(n), active(n);
      prims(x.data(), y.data(), z.data(), n, block, sum.data(), bcast.data(), scan.data(),
            seg.data(), vote.data(), active.data());
      const cudaError_t err = cudaGetLastError();
      int bad = 0;
      for (unsigned b = 0; b < blocks; ++b) {
        for (unsigned w = 0; w * 32U < block; ++w) {
          const unsigned lanes = std::min(32U, block - w * 32U);
          const int first = static_cast<int>(b * block + w * 32U);
          std::vector<real32_T> s(lanes);
          std::vector<int32_T> v(lanes);
          std::vector<real_T> d(lanes);
          for (unsigned l = 0; l < lanes; ++l) {
            const int i = first + static_cast<int>(l);
            s[l] = i < n ? x[i] : 0.0F;
            v[l] = i < n ? y[i] : 0;
            d[l] = i < n ? z[i] : 0.0;
          }
          for (unsigned o = 16; o > 0; o >>= 1) {
            const std::vector<real32_T> before = s;
            for (unsigned l = 0; l < lanes; ++l) s[l] += (l ^ o) < lanes ? before[l ^ o] : before[l];
          }
          std::vector<int32_T> bc(lanes);
          for (unsigned l = 0; l < lanes; ++l) bc[l] = 3 < lanes ? v[3] : v[l];
          for (unsigned k = 1; k < 32; k <<= 1) {
            const std::vector<int32_T> before = v;
            for (unsigned l = 0; l < lanes; ++l)
              if (l >= k) v[l] += before[l - k];
          }
          std::vector<real_T> dd = d;
          for (unsigned l = 0; l < lanes; ++l)
            dd[l] = d[l] + ((l % 8) + 2 < 8 && l + 2 < lanes ? d[l + 2] : d[l]);
          bool any = false, all = true;
          for (unsigned l = 0; l < lanes; ++l) {
            any = any || (first + static_cast<int>(l) < n && x[first + l] > 8.0F);
            all = all && first + static_cast<int>(l) < n;
          }
          const uint32_T mask = lanes == 32 ? 0xFFFFFFFFU : (1U << lanes) - 1U;
          for (unsigned l = 0; l < lanes; ++l) {
            const int i = first + static_cast<int>(l);
            if (i >= n) continue;
            const uint32_T want_vote = (any ? 1U : 0U) | (all ? 2U : 0U);
            const bool wrong_votes = vote[i] != want_vote || active[i] != mask;
            const bool wrong_shuffles =
                full_warps && (sum[i] != s[l] || bcast[i] != bc[l] || scan[i] != v[l] || seg[i] != dd[l]);
            if ((wrong_votes || wrong_shuffles) && bad < 4) {
              std::printf("  block %u lane %u (i %d): vote %u/%u active %x/%x sum %g/%g bcast %d/%d scan %d/%d seg %g/%g\n",
                          b, w * 32U + l, i, vote[i], want_vote, active[i], mask, sum[i], s[l], bcast[i], bc[l],
                          scan[i], v[l], seg[i], dd[l]);
            }
            bad += wrong_votes + wrong_shuffles;
          }
        }
      }
      ++runs;
      std::printf("n %4d block %3u: %d wrong%s\n", n, block, bad, err == cudaSuccess ? "" : "; CUDA error");
      if (bad != 0 || err != cudaSuccess) ++failures;
    }
  }
  std::printf("warp_primitives: %d of %d configurations wrong\n", failures, runs);
  return failures == 0 ? 0 : 1;
}
