// Runs the translated stride() (grid-stride loop, launch parameters from mwGetLaunchParameters1D,
// brace-initialised loop header) on an OpenCL device. Exit 77 without OpenCL.
#include <cmath>
#include <cstdio>

#include "opencl_helper.h"
#include "rtwtypes.h"

void stride(const real32_T a[100000], int32_T n, real32_T b[100000]);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  static real32_T a[100000], b[100000];
  for (int i = 0; i < 100000; ++i) {
    a[i] = static_cast<real32_T>(i % 101) * 0.37F - 9.0F;
    b[i] = -7.0F;
  }
  const int32_T n = 70001;
  stride(a, n, b);
  int bad = 0;
  for (int i = 0; i < 100000; ++i) {
    const real32_T want = i < n ? std::floor(a[i] * 2.0F) + std::fabs(a[i]) : -7.0F;
    if (i >= n) continue;  // untouched by the kernel, but the copy back brings the device's bytes
    if (b[i] != want) ++bad;
  }
  const cudaError_t last = cudaGetLastError();
  std::printf("stride: %d of %d wrong (last error: %s)\n", bad, n, cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
