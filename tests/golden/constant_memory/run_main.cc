// Runs the translated lut() on an OpenCL device: the table reaches the kernel through
// cudaMemcpyToSymbol("const_table") and the extra __constant argument; const_steps is a
// program-scope __constant. Exit 77 without an OpenCL platform.
#include <cstdio>

#include "opencl_helper.h"
#include "rtwtypes.h"

void lut(const real_T table[256], const uint8_T idx[1024], real_T out[1024]);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  static real_T table[256];
  static uint8_T idx[1024];
  static real_T out[1024];
  for (int i = 0; i < 256; ++i) table[i] = 0.5 * i;
  for (int i = 0; i < 1024; ++i) idx[i] = static_cast<uint8_T>((i * 7) & 255);
  lut(table, idx, out);
  const int steps[4] = {1, 2, 4, 8};
  int bad = 0;
  for (int i = 0; i < 1024; ++i)
    if (out[i] != table[idx[i]] * steps[i & 3]) ++bad;
  const cudaError_t last = cudaGetLastError();
  std::printf("lut: %d of 1024 wrong (last error: %s)\n", bad, cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
