// Runs the translated stencil() (__local tile, hoisted nested __local array, barrier) on an
// OpenCL device and checks the 3-point average. Exit 77 without OpenCL.
#include <cstdio>

#include "opencl_helper.h"
#include "rtwtypes.h"

void stencil(const real32_T in[4096], real32_T out[4096]);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  static real32_T in[4096];
  static real32_T out[4096];
  for (int i = 0; i < 4096; ++i) in[i] = static_cast<real32_T>(i % 17);
  stencil(in, out);
  int bad = 0;
  for (int gx = 0; gx < 4096; ++gx) {
    const int tx = gx % 256;
    // The kernel's edges come from the block's first thread: in[gx-1] and in[gx+256] for tx == 0.
    const int block0 = gx - tx;
    const real32_T left = tx == 0 ? (block0 > 0 ? in[block0 - 1] : 0.0F) : in[gx - 1];
    const real32_T right = tx == 255 ? (block0 + 256 < 4096 ? in[block0 + 256] : 0.0F) : in[gx + 1];
    const real32_T want = (left + in[gx] + right) / 3.0F;
    if (out[gx] != want) ++bad;
  }
  const cudaError_t last = cudaGetLastError();
  std::printf("stencil: %d of 4096 wrong (last error: %s)\n", bad, cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
