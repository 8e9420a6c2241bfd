// Runs the translated mixed() (scalars packed into one struct buffer, as on the Kalray target) on
// an OpenCL device and checks every element against the CUDA semantics. Exit 77 without OpenCL.
#include <cstdio>

#include "opencl_helper.h"
#include "rtwtypes.h"

void mixed(const real_T x[512], real_T y[512]);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  static real_T x[512];
  static real_T y[512];
  for (int i = 0; i < 512; ++i) x[i] = (i - 256) * 0.25;
  mixed(x, y);
  int bad = 0;
  for (int i = 0; i < 512; ++i) {
    real_T v = x[i] * 2.5 + 3.0 + 0.0;  // shift 3, seed 42 & 1 == 0
    if (v < -1.0) v = -1.0;             // clampOn, lo = -1
    if (y[i] != v) ++bad;
  }
  const cudaError_t last = cudaGetLastError();
  std::printf("mixed: %d of 512 wrong (last error: %s)\n", bad, cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
