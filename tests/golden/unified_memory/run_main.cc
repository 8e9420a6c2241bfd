// Runs the translated um(): unified-memory mode (cudaMallocManaged arrays the host fills and
// reads with memcpy, two kernels in a row, cudaDeviceSynchronize before the host reads), against
// the same arithmetic on the host. Exit 77 without OpenCL.
#include <cstdio>

#include "opencl_helper.h"
#include "um.h"

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  real_T x[300], y[300];
  // Multiples of 1/8: every product and sum is exact, so a contracted multiply-add (OpenCL and
  // nvcc both may fuse x * x - 1.0) gives the same bits as the host.
  for (int k = 0; k < 300; ++k) x[k] = 0.125 * k - 4.0;
  um(x, y);
  int bad = 0;
  for (int k = 0; k < 300; ++k)
    if (y[k] != x[k] * x[k] - 1.0 + static_cast<real_T>(k)) ++bad;
  const cudaError_t last = cudaGetLastError();
  std::printf("unified memory: %d of 300 wrong (last error: %s)\n", bad, cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
