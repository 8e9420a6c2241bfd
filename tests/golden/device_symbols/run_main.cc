// Runs the translated symbols(): file-scope __device__ variables — a scalar counter bumped with
// atomicAdd, an array, a struct read by a helper and written by the kernel — filled with
// cudaMemcpyToSymbol and read back with cudaMemcpyFromSymbol, on an OpenCL device, against the
// results CUDA gives. Exact comparison; sizes 1, 31, 33, 1000, 4097. Exit 77 without OpenCL.
#include <cstdio>
#include <vector>

#include "opencl_helper.h"
#include "symbols_types.h"

void symbols(const real_T x[], int32_T n, real_T scale, int32_T* count, real_T out[8], stats_T* s);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  int failures = 0;
  for (int n : {1, 31, 33, 1000, 4097}) {
    std::vector<real_T> x(n);
    for (int i = 0; i < n; ++i) x[i] = (i % 3 == 0 ? -1.0 : 1.0) * (0.5 + i);
    int32_T count = -1;
    real_T out[8];
    for (real_T& o : out) o = -99.0;
    stats_T s{};
    symbols(x.data(), n, 1.5, &count, out, &s);
    const cudaError_t err = cudaGetLastError();
    int bad = count != n;
    int hits = 0;
    for (int i = 0; i < n; ++i) hits += x[i] > 0.0;
    bad += s.hits != hits;
    bad += s.scale != 1.5;
    for (int i = 0; i < 8; ++i) bad += out[i] != (i < n ? x[i] * 1.5 : 0.0);  // symbols start zeroed
    for (int i = 0; i < 4; ++i) bad += s.peak[i] != (i < n ? static_cast<real32_T>(x[i] * 2.0) : 0.0F);
    std::printf("n %4d: %d wrong; count %d (want %d), hits %d (want %d)%s\n", n, bad, count, n,
                s.hits, hits, err == cudaSuccess ? "" : "; CUDA error");
    if (bad != 0 || err != cudaSuccess) ++failures;
  }
  std::printf("device_symbols: %d of 5 sizes wrong\n", failures);
  return failures == 0 ? 0 : 1;
}
