// Runs the translated signs(): GPU Coder's device helper mwGpuSign (MATLAB's sign) on doubles and
// floats, provided by gc2cl_device.h. Checked against MATLAB's definition: -1, 0 or 1, NaN stays
// NaN, -0 gives 0. Exit 77 without OpenCL.
#include <cmath>
#include <cstdio>
#include <limits>

#include "opencl_helper.h"
#include "signs.h"

namespace {
template <typename T>
bool same_sign(T got, T x) {
  if (std::isnan(x)) return std::isnan(got);
  const T want = x > 0 ? T(1) : (x < 0 ? T(-1) : T(0));
  return got == want && !std::signbit(got) == !std::signbit(want);
}
}  // namespace

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  real_T x[33], sx[33];
  real32_T f[33], sf[33];
  for (int k = 0; k < 33; ++k) {
    x[k] = (k - 16) * 0.37;
    f[k] = static_cast<real32_T>((16 - k) * 1e-3);
  }
  x[0] = std::numeric_limits<double>::quiet_NaN();
  x[1] = -0.0;
  x[2] = -std::numeric_limits<double>::infinity();
  x[3] = std::numeric_limits<double>::denorm_min();
  f[0] = std::numeric_limits<float>::quiet_NaN();
  f[1] = -0.0F;
  signs(x, f, sx, sf);
  int bad = 0;
  for (int k = 0; k < 33; ++k) bad += !same_sign(sx[k], x[k]) + !same_sign(sf[k], f[k]);
  const cudaError_t last = cudaGetLastError();
  std::printf("mwGpuSign: %d of 66 wrong (last error: %s)\n", bad, cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
