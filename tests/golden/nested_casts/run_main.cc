// Runs the translated nested(): a boolean_T cast around an int32_T cast (two rules of one phase
// matching nested spans) and a three-deep chain, against the same C++ casts on the host; values
// chosen around the truncation edges (0.4, -0.6, 0.5, 1.0, ...). Exit 77 without OpenCL.
#include <cstdio>

#include "nested.h"
#include "opencl_helper.h"

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  real_T x[37];
  for (int k = 0; k < 37; ++k) x[k] = 0.2 * k - 3.1 + (k % 3 == 0 ? 0.05 : 0.0);
  boolean_T b[37];
  int32_T c[37];
  nested(x, b, c);
  int bad = 0;
  for (int k = 0; k < 37; ++k) {
    const boolean_T want_b = static_cast<boolean_T>(static_cast<int32_T>(x[k]));
    const int32_T want_c = static_cast<int32_T>(static_cast<boolean_T>(static_cast<int32_T>(
                               static_cast<real32_T>(x[k]) * 2.0F))) + static_cast<int32_T>(x[k]);
    if (b[k] != want_b || c[k] != want_c) ++bad;
  }
  const cudaError_t last = cudaGetLastError();
  std::printf("nested casts: %d of 37 wrong (last error: %s)\n", bad, cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
