// Runs the translated gemm() (cublasDgemm with B transposed, cublasSgemv transposed) on an OpenCL
// device through gc2cl::blas, against loops. Exit 77 without OpenCL.
#include <cmath>
#include <cstdio>

#include "gemm.h"
#include "opencl_helper.h"

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  real_T a[15], b[10], c[6];
  real32_T m[15], x[5], y[3];
  for (int i = 0; i < 15; ++i) a[i] = 0.5 * i - 3.0, m[i] = 0.25F * static_cast<real32_T>(i % 7) - 0.5F;
  for (int i = 0; i < 10; ++i) b[i] = 1.0 - 0.3 * i;
  for (int i = 0; i < 5; ++i) x[i] = 1.0F + static_cast<real32_T>(i);
  gemm(a, b, m, x, c, y);
  double worst = 0, worst_single = 0;
  // c (3x2) = a (3x5) * b^T, b stored 2x5.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) {
      double s = 0;
      for (int p = 0; p < 5; ++p) s += a[i + 3 * p] * b[j + 2 * p];
      worst = std::fmax(worst, std::fabs(c[i + 3 * j] - s) / (std::fabs(s) + 1));
    }
  // y (3) = 2 * m^T x, m stored 5x3.
  for (int j = 0; j < 3; ++j) {
    double s = 0;
    for (int p = 0; p < 5; ++p) s += m[p + 5 * j] * x[p];
    worst_single = std::fmax(worst_single, std::fabs(y[j] - 2 * s) / (std::fabs(2 * s) + 1));
  }
  std::printf("gemm: worst relative error %.3g (double), %.3g (single)\n", worst, worst_single);
  return worst <= 1e-12 && worst_single <= 1e-5 ? 0 : 1;
}
