// Runs the translated half_ops() — half precision kernels as GPU Coder emits them (static_cast<__half>
// from float and from double, __float2half, a __half local, half arithmetic by operators and by
// __hadd/__hdiv, a half emxArray by value) — on an OpenCL device without cl_khr_fp16, against CUDA's
// semantics as helper_runtime's host cuda_fp16.h models them. Conversions and single operations must
// match bit for bit (round to nearest even, one rounding from the source type: the double inputs
// include values that rounding through float would get wrong). (a - h) * (a - h) is computed in float
// and rounded once where CUDA rounds each of its 3 operations: within 1 ulp per operation (3 ulp).
// Sizes 1, 31, 33, 1000, 4097. Exit 77 without OpenCL.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "cuda_fp16.h"
#include "opencl_helper.h"
#include "rtwtypes.h"

void half_ops(const real32_T a[], const real_T b[], int32_T n, __half a_h[], __half b_h[],
              __half sq[], __half sum[], __half quot[]);

namespace {

std::uint16_t bits(__half h) { return __half_as_ushort(h); }

// Distance in units in the last place; NaN against NaN is 0, NaN against a number is huge.
long ulps(__half x, __half y) {
  const bool nx = __hisnan(x), ny = __hisnan(y);
  if (nx || ny) return nx && ny ? 0 : 1L << 20;
  auto ordered = [](std::uint16_t b) {
    return (b & 0x8000U) ? -static_cast<long>(b & 0x7fffU) : static_cast<long>(b);
  };
  return std::labs(ordered(bits(x)) - ordered(bits(y)));
}

}  // namespace

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  const float inf = std::numeric_limits<float>::infinity();
  const float edges_a[] = {0.0F, -0.0F, 1.0F, 1.00048828125F /* 1 + 2^-11: a tie, to even */,
                           65504.0F, 65520.0F /* rounds to infinity */, 5.9604645e-8F /* 2^-24 */,
                           2.9802322e-8F /* 2^-25: a tie, to 0 */, -3.0F, inf, -inf,
                           std::numeric_limits<float>::quiet_NaN(), 0.1F, 1e-5F, 333.3F};
  // 1 + 2^-11 + 2^-40: above the tie in double, the tie itself once rounded to float.
  const double edges_b[] = {1.0 + std::ldexp(1.0, -11) + std::ldexp(1.0, -40),
                            -(1.0 + std::ldexp(1.0, -11) + std::ldexp(1.0, -40)),
                            2048.0 + 1.0 + std::ldexp(1.0, -30), 0.0, -7.5, 1e-6, 65519.999, 3.0,
                            0.3, 12345.678, std::numeric_limits<double>::quiet_NaN(), 0.0009765625};
  std::uint64_t seed = 42;
  auto next = [&seed] {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  int failures = 0;
  for (int n : {1, 31, 33, 1000, 4097}) {
    std::vector<real32_T> a(n);
    std::vector<real_T> b(n);
    for (int i = 0; i < n; ++i) {
      const int ea = static_cast<int>(sizeof edges_a / sizeof edges_a[0]);
      const int eb = static_cast<int>(sizeof edges_b / sizeof edges_b[0]);
      a[i] = i < ea ? edges_a[i] : static_cast<float>((next() - 0.5) * std::pow(10.0, next() * 8 - 4));
      b[i] = i < eb ? edges_b[(i + n) % eb] : (next() - 0.5) * std::pow(10.0, next() * 8 - 4);
    }
    std::vector<__half> a_h(n), b_h(n), sq(n), sum(n), quot(n);
    half_ops(a.data(), b.data(), n, a_h.data(), b_h.data(), sq.data(), sum.data(), quot.data());
    const cudaError_t err = cudaGetLastError();
    int bad_conv = 0, bad_ops = 0, bad_sq = 0;
    long worst_sq = 0;
    for (int i = 0; i < n; ++i) {
      const __half want_a = __float2half_rn(a[i]);
      const __half want_b = __double2half(b[i]);
      if (ulps(a_h[i], want_a) != 0 || ulps(b_h[i], want_b) != 0) {
        if (bad_conv++ == 0)
          std::printf("  n %d [%d]: a %.9g -> %04x (CUDA %04x), b %.17g -> %04x (CUDA %04x)\n", n, i,
                      a[i], bits(a_h[i]), bits(want_a), b[i], bits(b_h[i]), bits(want_b));
      }
      if (ulps(sum[i], __hadd(want_a, want_b)) != 0 || ulps(quot[i], __hdiv(want_a, want_b)) != 0) {
        if (bad_ops++ == 0)
          std::printf("  n %d [%d]: sum %04x (CUDA %04x), quotient %04x (CUDA %04x)\n", n, i,
                      bits(sum[i]), bits(__hadd(want_a, want_b)), bits(quot[i]),
                      bits(__hdiv(want_a, want_b)));
      }
      const __half d = want_a - want_b;
      const long u = ulps(sq[i], d * d);
      worst_sq = std::max(worst_sq, u);
      if (u > 3 && bad_sq++ == 0)
        std::printf("  n %d [%d]: (a - b)^2 %04x, CUDA %04x: %ld ulp\n", n, i, bits(sq[i]),
                    bits(d * d), u);
    }
    const bool ok = err == cudaSuccess && bad_conv == 0 && bad_ops == 0 && bad_sq == 0;
    std::printf("n %4d: %d conversions, %d single operations wrong; (a - b)^2 within %ld ulp%s\n", n,
                bad_conv, bad_ops, worst_sq, err == cudaSuccess ? "" : "; CUDA error");
    if (!ok) ++failures;
  }
  std::printf("half_storage: %d of 5 sizes wrong\n", failures);
  return failures == 0 ? 0 : 1;
}
