// Runs the translated resident(): the R2019b emxArray layout, where the kernel takes pointers to
// device-resident copies of the structs and reads x->data, x->size[k] and writes y->data. The
// struct's device pointers are read back at launch (gc2cl::resident_emx_data/_size). Checked
// against the same arithmetic on the host, for a 3x37 array (grid-stride over 111 elements) and
// a 1x1 one. Exit 77 without OpenCL.
#include <cstdio>
#include <vector>

#include "opencl_helper.h"
#include "resident.h"

namespace {
int run(int rows, int cols) {
  const int n = rows * cols;
  std::vector<real_T> xd(static_cast<std::size_t>(n)), yd(static_cast<std::size_t>(n), -1.0);
  for (int k = 0; k < n; ++k) xd[static_cast<std::size_t>(k)] = 0.5 * k - 7.25;
  int32_T xs[2] = {rows, cols}, ys[2] = {rows, cols};
  emxArray_real_T x{xd.data(), xs, n, 2, false};
  emxArray_real_T y{yd.data(), ys, n, 2, false};
  const real_T scale = -1.5;
  resident(&x, scale, &y);
  int bad = 0;
  for (int k = 0; k < n; ++k)
    if (yd[static_cast<std::size_t>(k)] != xd[static_cast<std::size_t>(k)] * scale + rows) ++bad;
  std::printf("resident %dx%d: %d of %d wrong\n", rows, cols, bad, n);
  return bad;
}
}  // namespace

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  const int bad = run(3, 37) + run(1, 1);
  const cudaError_t e = cudaGetLastError();
  std::printf("last error: %s\n", cudaGetErrorName(e));
  return bad == 0 && e == cudaSuccess ? 0 : 1;
}
