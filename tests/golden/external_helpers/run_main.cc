// Runs the translated clip(), whose kernel calls a __device__ helper that another TU of the export
// defines (reduce_codegen.cu, relocatable device code), itself calling a second one — on an OpenCL
// device, against the same comparisons on the CPU. Exact (only comparisons and negations); sizes 1,
// 31, 33, 1000, 4097. Exit 77 without OpenCL.
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "opencl_helper.h"
#include "rtwtypes.h"

void clip(const real_T x[], int32_T n, real_T y[]);

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  auto maxf = [](real_T a, real_T b) { return a > b ? a : b; };
  int failures = 0;
  for (int n : {1, 31, 33, 1000, 4097}) {
    std::vector<real_T> x(n), y(n, -99.0);
    for (int i = 0; i < n; ++i) x[i] = std::sin(0.37 * i) * 4.0;
    if (n > 2) x[2] = std::numeric_limits<real_T>::quiet_NaN();
    clip(x.data(), n, y.data());
    const cudaError_t err = cudaGetLastError();
    int bad = 0;
    for (int i = 0; i < n; ++i) {
      const real_T want = -maxf(-maxf(x[i], -1.0), -2.5);
      if (!(y[i] == want || (std::isnan(y[i]) && std::isnan(want)))) ++bad;
    }
    std::printf("n %4d: %d wrong%s\n", n, bad, err == cudaSuccess ? "" : "; CUDA error");
    if (bad != 0 || err != cudaSuccess) ++failures;
  }
  std::printf("external_helpers: %d of 5 sizes wrong\n", failures);
  return failures == 0 ? 0 : 1;
}
