// Runs the translated atomics() — CUDA atomics of every width GPU Coder emits, on __shared__ and
// global memory: atomicAdd/atomicOr on a __shared__ tile, atomicInc/atomicDec wrapping at their
// limit, 64-bit atomicMax/atomicAdd/atomicXor/atomicMin, float atomicExch returning the old value —
// on an OpenCL device, against the results CUDA's semantics give whatever the order of the threads
// (every operation here commutes, or each thread has its own element). Exact comparison; sizes 1,
// 31, 33, 1000, 4097 with blocks of 96 threads. Exit 77 without OpenCL.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "opencl_helper.h"
#include "rtwtypes.h"

void atomics(const int32_T x[], int32_T n, uint32_T hist[16], uint32_T counters[2],
             unsigned long long int wide[3], long long int swide[1], real32_T f[], real32_T fold[]);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  std::uint32_t seed = 12345U;
  int failures = 0;
  for (int n : {1, 31, 33, 1000, 4097}) {
    std::vector<int32_T> x(n);
    std::vector<real32_T> f(n), fold(n, -1.0F), f_in(n);
    for (int i = 0; i < n; ++i) {
      seed = seed * 1664525U + 1013904223U;
      x[i] = static_cast<int32_T>(seed >> 8) - (1 << 23);
      f_in[i] = f[i] = static_cast<real32_T>(i) + 0.25F;
    }
    uint32_T hist[16] = {};
    uint32_T counters[2] = {3U, 4U};
    unsigned long long int wide[3] = {7ULL, 1ULL, 0ULL};
    long long int swide[1] = {5LL};
    atomics(x.data(), n, hist, counters, wide, swide, f.data(), fold.data());
    const cudaError_t err = cudaGetLastError();

    uint32_T want_hist[16] = {};
    uint32_T inc = 3U, dec = 4U;
    unsigned long long int want_wide[3] = {7ULL, 1ULL, 0ULL};
    long long int want_swide = 5LL;
    for (int i = 0; i < n; ++i) {
      ++want_hist[static_cast<uint32_T>(x[i]) & 15U];
      inc = inc >= 6U ? 0U : inc + 1U;                  // atomicInc(&c, 6)
      dec = (dec == 0U || dec > 9U) ? 9U : dec - 1U;    // atomicDec(&c, 9)
      const unsigned long long int m = static_cast<unsigned long long int>(x[i] & 65535) << 32;
      if (m > want_wide[0]) want_wide[0] = m;
      want_wide[1] += static_cast<unsigned long long int>(x[i] & 255) << 33;
      want_wide[2] ^= 1ULL << static_cast<uint32_T>(x[i] & 63);
      const long long int s = static_cast<long long int>(x[i]) * -4294967296LL;
      if (s < want_swide) want_swide = s;
    }
    int bad = 0;
    for (int b = 0; b < 16; ++b) bad += hist[b] != want_hist[b];
    bad += counters[0] != inc;
    bad += counters[1] != dec;  // atomicAnd with all ones after the decrements leaves it as is
    for (int w = 0; w < 3; ++w) bad += wide[w] != want_wide[w];
    bad += swide[0] != want_swide;
    for (int i = 0; i < n; ++i)
      bad += fold[i] != f_in[i] || f[i] != static_cast<real32_T>(x[i]) * 0.5F;
    std::printf("n %4d: %d wrong; inc %u (want %u), dec %u (want %u), max %llx (want %llx), "
                "xor %llx (want %llx), min %lld (want %lld)%s\n",
                n, bad, counters[0], inc, counters[1], dec, wide[0], want_wide[0], wide[2],
                want_wide[2], swide[0], want_swide, err == cudaSuccess ? "" : "; CUDA error");
    if (bad != 0 || err != cudaSuccess) ++failures;
  }
  std::printf("atomics_widths: %d of 5 sizes wrong\n", failures);
  return failures == 0 ? 0 : 1;
}
