// Runs the translated lusolve() (cusolverDnDgetrf + getrs through MWCUSOLVERUtils) on an OpenCL
// device through gc2cl::solver: a solve checked by its residual, and devInfo on a singular matrix.
// Exit 77 without OpenCL.
#include <cmath>
#include <cstdio>

#include "lusolve.h"
#include "opencl_helper.h"

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  real_T A[25], B[5] = {1, -2, 3, 0.5, 4}, x[5] = {0, 0, 0, 0, 0};
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) A[i + 5 * j] = (i == j ? 6.0 : 0.0) + std::sin(1.0 + i + 7 * j);
  const int32_T info = lusolve(A, B, x);
  double worst = 0;
  for (int i = 0; i < 5; ++i) {
    double s = 0;
    for (int j = 0; j < 5; ++j) s += A[i + 5 * j] * x[j];
    worst = std::fmax(worst, std::fabs(s - B[i]));
  }
  real_T S[25] = {0}, y[5];
  for (int i = 0; i < 25; ++i) S[i] = (i % 5 == 3) ? 0.0 : A[i];  // row 4 zero: U(4,4) = 0
  const int32_T singular = lusolve(S, B, y);
  std::printf("lusolve: info %d, residual %.3g; singular matrix info %d (want > 0)\n", info, worst, singular);
  return info == 0 && worst <= 1e-12 && singular > 0 ? 0 : 1;
}
