// Runs the translated spectrum() (a batched cufftPlanMany forward Z2Z, an acquireCUFFTPlan
// in-place inverse) on an OpenCL device through gc2cl::fft, against a naive DFT.
// Exit 77 without OpenCL.
#include <cmath>
#include <complex>
#include <cstdio>

#include "opencl_helper.h"
#include "spectrum.h"

namespace {
// out[k] = sum_j in[j] e^(sign 2 pi i jk / n), unnormalised like cuFFT.
void dft(const creal_T* in, int n, int sign, std::complex<double>* out) {
  for (int k = 0; k < n; ++k) {
    std::complex<double> s = 0;
    for (int j = 0; j < n; ++j) s += std::complex<double>(in[j].re, in[j].im) * std::polar(1.0, sign * 2 * M_PI * j * k / n);
    out[k] = s;
  }
}
}  // namespace

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  creal_T x[64], y[64], z[32];
  for (int i = 0; i < 64; ++i) x[i] = creal_T{std::cos(0.3 * i), 0.1 * i - 2};
  spectrum(x, y, z);
  double worst = 0;
  std::complex<double> want[64];
  for (int b = 0; b < 4; ++b) dft(x + 16 * b, 16, -1, want + 16 * b);
  for (int i = 0; i < 64; ++i) worst = std::fmax(worst, std::abs(std::complex<double>(y[i].re, y[i].im) - want[i]));
  dft(x, 32, 1, want);
  for (int i = 0; i < 32; ++i) worst = std::fmax(worst, std::abs(std::complex<double>(z[i].re, z[i].im) - want[i]));
  std::printf("spectrum: worst absolute error %.3g (values up to ~100)\n", worst);
  return worst <= 1e-10 ? 0 : 1;
}
