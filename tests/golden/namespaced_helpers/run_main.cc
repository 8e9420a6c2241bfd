// Runs the translated ns(): device helpers defined inside `namespace coder { namespace internal
// { ... } }` (R2021+ output) and called as coder::clampUnit(coder::internal::applyGain(...)),
// the qualified call broken over two lines. Checked against the same arithmetic on the host.
// Exit 77 without OpenCL.
#include <cstdio>

#include "ns.h"
#include "opencl_helper.h"

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  real_T x[45], y[45];
  for (int k = 0; k < 45; ++k) x[k] = 0.11 * k - 2.4;
  const real_T g = 0.75;
  ns(x, g, y);
  int bad = 0;
  for (int k = 0; k < 45; ++k) {
    const real_T v = x[k] * g;
    const real_T want = v > 1.0 ? 1.0 : (v < -1.0 ? -1.0 : v);
    if (y[k] != want) ++bad;
  }
  const cudaError_t last = cudaGetLastError();
  std::printf("namespaced helpers: %d of 45 wrong (last error: %s)\n", bad,
              cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
