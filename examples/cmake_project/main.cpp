// Calls the translated GPU Coder entry point and checks its result on the host. Exit 77 when no
// OpenCL device is available (CTest then reports the example as skipped).
#include <cmath>
#include <cstdio>

#include "opencl_helper.h"
#include "scale.h"

int main() {
  int devices = 0;
  if (cudaGetDeviceCount(&devices) != cudaSuccess || devices == 0) {
    std::printf("no OpenCL device\n");
    return 77;
  }
  static real_T x[1024];
  static real_T y[1024];
  for (int i = 0; i < 1024; ++i) x[i] = 0.5 * i;
  scale(x, 3.0, y);
  cudaError_t err = cudaGetLastError();
  if (err != cudaSuccess) {
    std::printf("CUDA emulation error: %s\n", cudaGetErrorString(err));
    return 1;
  }
  for (int i = 0; i < 1024; ++i) {
    if (std::fabs(y[i] - 3.0 * x[i]) > 1e-12) {
      std::printf("mismatch at %d: %g != %g\n", i, y[i], 3.0 * x[i]);
      return 1;
    }
  }
  std::printf("scale_demo: 1024 values ok\n");
  return 0;
}
