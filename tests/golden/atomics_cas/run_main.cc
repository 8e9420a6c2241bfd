// Runs the translated accum() (double CAS-loop atomics, integer and native float atomicAdd) on an
// OpenCL device.
// Exit 77 without OpenCL.
#include <cstdio>

#include "opencl_helper.h"
#include "rtwtypes.h"

void accum(const real_T x[10000], real_T *total, int32_T *count, real32_T *fsum);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  static real_T x[10000];
  real_T want = 0.0;
  int32_T want_count = 0;
  for (int i = 0; i < 10000; ++i) {
    x[i] = (i % 3 == 0) ? -1.0 : 0.5;  // sums of 0.5 are exact in any order
    if (x[i] > 0.0) {
      want += x[i];
      ++want_count;
    }
  }
  real_T total = -1.0;
  int32_T count = -1;
  real32_T fsum = -1.0F;
  accum(x, &total, &count, &fsum);
  std::printf("accum: total %.1f (want %.1f), count %d (want %d), float sum %.1f (want %.1f)\n",
              total, want, count, want_count, static_cast<double>(fsum), want);
  return (total == want && count == want_count && static_cast<real_T>(fsum) == want) ? 0 : 1;
}
