// Runs the translated stencilk() (two overloads of stencilKernel renamed, overloadable helpers)
// on an OpenCL device. Exit 77 without OpenCL.
#include <cstdio>

#include "opencl_helper.h"
#include "rtwtypes.h"

void stencilk(const real32_T a[8160], const int32_T b[8160], real32_T c[8160], int32_T d[8160]);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  static real32_T a[8160], c[8160];
  static int32_T b[8160], d[8160];
  for (int i = 0; i < 8160; ++i) {
    a[i] = static_cast<real32_T>(i % 5) * 0.5F;
    b[i] = i % 13;
  }
  stencilk(a, b, c, d);
  int bad = 0;
  for (int i = 0; i < 8160; ++i) {
    if (c[i] != (a[i] < 1.0F ? a[i] : 1.0F)) ++bad;
    if (d[i] != (b[i] < 7 ? b[i] : 7)) ++bad;
  }
  const cudaError_t last = cudaGetLastError();
  std::printf("stencilk: %d wrong (last error: %s)\n", bad, cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
