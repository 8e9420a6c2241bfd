// Runs the translated tiles(): one __device__ helper called on a __shared__ tile, on a per-thread
// array, on a kernel buffer and with a scalar's address, each time with a __constant__ table, and
// a helper passing its pointer on to another — on an OpenCL device, against the same float
// arithmetic on the CPU. Within 2 ulp (OpenCL C may contract a * b + c into an fma); a clone given
// the wrong memory would read garbage or not build. Sizes 1, 31, 33, 1000, 4097 in blocks of 64.
// Exit 77 without OpenCL.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "opencl_helper.h"
#include "rtwtypes.h"

void tiles(const real32_T x[], int32_T n, real32_T y[]);

namespace {

const real32_T k_w[3] = {0.25F, 0.5F, 0.25F};
real32_T dot3(const real32_T* a) { return (a[0] * k_w[0] + a[1] * k_w[1]) + a[2] * k_w[2]; }

std::int32_t ulps(float a, float b) {
  std::int32_t ia, ib;
  std::memcpy(&ia, &a, 4);
  std::memcpy(&ib, &b, 4);
  if (ia < 0) ia = INT32_MIN - ia;
  if (ib < 0) ib = INT32_MIN - ib;
  return ia > ib ? ia - ib : ib - ia;
}

}  // namespace

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  int failures = 0;
  for (int n : {1, 31, 33, 1000, 4097}) {
    std::vector<real32_T> x(n), y(n, -1.0F);
    for (int i = 0; i < n; ++i) x[i] = std::sin(0.7F * static_cast<float>(i)) * 3.0F + 0.125F * (i % 5);
    tiles(x.data(), n, y.data());
    const cudaError_t err = cudaGetLastError();
    int bad = 0, worst = 0;
    for (int i = 0; i < n; ++i) {
      // The block's tile: x[block start - 1 .. block start + 64], 0 outside 0..n-1.
      auto at = [&](int j) { return j >= 0 && j < n ? x[j] : 0.0F; };
      const real32_T own[3] = {at(i - 1), i < n ? x[i] : 0.0F, at(i + 1)};
      real32_T acc = 0.0F;
      acc += dot3(own);  // smooth_at(tile, t + 1): the same three tile values
      acc += dot3(own);
      const int k = i < n - 1 && i > 0 ? i : 1;
      if (n >= 3) acc += dot3(&x[k - 1]);
      const int u = ulps(y[i], acc);
      worst = std::max(worst, u);
      if (u > 2 && bad++ == 0) std::printf("  n %d [%d]: %.9g, want %.9g\n", n, i, y[i], acc);
    }
    std::printf("n %4d: %d wrong, within %d ulp%s\n", n, bad, worst,
                err == cudaSuccess ? "" : "; CUDA error");
    if (bad != 0 || err != cudaSuccess) ++failures;
  }
  std::printf("helper_address_spaces: %d of 5 sizes wrong\n", failures);
  return failures == 0 ? 0 : 1;
}
