// Runs the translated gain(): __constant__ tables filled with cudaMemcpyToSymbol and read inside
// __device__ helpers, one helper calling another, a kernel that never names the table itself —
// on an OpenCL device, against the same arithmetic on the CPU. Within 4 ulp: OpenCL C lets the
// compiler contract a + b * c into one fma (the CPU build does not); indices and the table lookup
// are exact, so a wrong or missing table shows as a gross difference. Sizes 1, 31, 33, 1000, 4097.
// Exit 77 without OpenCL.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "opencl_helper.h"
#include "rtwtypes.h"

void gain(const real_T table[64], const int32_T shift[2], const real_T x[], int32_T n, real_T y[]);

namespace {

real_T interp(const real_T* g, real_T x) {
  const real_T t = std::fmin(std::fmax(x, 0.0), 62.999);
  const int32_T k = static_cast<int32_T>(std::floor(t));
  return g[k] + (t - static_cast<real_T>(k)) * (g[k + 1] - g[k]);
}

std::int64_t ulps(double a, double b) {
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, 8);
  std::memcpy(&ib, &b, 8);
  if (ia < 0) ia = INT64_MIN - ia;
  if (ib < 0) ib = INT64_MIN - ib;
  return ia > ib ? ia - ib : ib - ia;
}

}  // namespace

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  real_T table[64];
  for (int i = 0; i < 64; ++i) table[i] = std::sin(0.1 * i) * 10.0 + i;
  const int32_T shift[2] = {3, 17};
  int failures = 0;
  for (int n : {1, 31, 33, 1000, 4097}) {
    std::vector<real_T> x(n), y(n, -1.0);
    for (int i = 0; i < n; ++i) x[i] = std::fmod(i * 0.37, 70.0) - 3.0;
    gain(table, shift, x.data(), n, y.data());
    const cudaError_t err = cudaGetLastError();
    int bad = 0;
    std::int64_t worst = 0;
    for (int i = 0; i < n; ++i) {
      const real_T want = 2.0 * interp(table, x[i] + shift[0]) +
                          (interp(table, static_cast<real_T>(shift[1])) + table[0]);
      const std::int64_t u = ulps(y[i], want);
      worst = std::max(worst, u);
      if (u > 4 && bad++ == 0) std::printf("  n %d [%d]: %.17g, want %.17g\n", n, i, y[i], want);
    }
    std::printf("n %4d: %d wrong, within %lld ulp%s\n", n, bad, static_cast<long long>(worst),
                err == cudaSuccess ? "" : "; CUDA error");
    if (bad != 0 || err != cudaSuccess) ++failures;
  }
  std::printf("constant_helpers: %d of 5 sizes wrong\n", failures);
  return failures == 0 ? 0 : 1;
}
