// Library emulation benchmark (not a test): cublasDgemm / cublasSgemm over CLBlast against a naive
// column-major triple loop, and a batched cufftExecZ2Z over clFFT against FFTW (FFTW_ESTIMATE),
// at n = 64, 128, 256. Every repetition runs both sides back to back (alternating which goes
// first); the medians are printed side by side. Device times include the call and the wait for
// its completion (cudaDeviceSynchronize), not the host<->device copies.
//   gc2cl_library_bench [repetitions]   (default 7)
#include <fftw3.h>

#include <algorithm>
#include <chrono>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#include "cublas_v2.h"
#include "cufft.h"

namespace {
using Clock = std::chrono::steady_clock;

double ms(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class T> void naive_gemm(int n, const T* a, const T* b, T* c) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      T s = 0;
      for (int p = 0; p < n; ++p) s += a[i + p * n] * b[p + j * n];
      c[i + j * n] = s;
    }
}

template <class T> void bench_gemm(cublasHandle_t h, int n, int reps) {
  const size_t count = static_cast<size_t>(n) * n;
  std::vector<T> a(count), b(count), c(count);
  for (size_t i = 0; i < count; ++i) a[i] = T(i % 13) / 13, b[i] = T(i % 7) / 7;
  T *da, *db, *dc;
  cudaMalloc(&da, count * sizeof(T));
  cudaMalloc(&db, count * sizeof(T));
  cudaMalloc(&dc, count * sizeof(T));
  cudaMemcpy(da, a.data(), count * sizeof(T), cudaMemcpyHostToDevice);
  cudaMemcpy(db, b.data(), count * sizeof(T), cudaMemcpyHostToDevice);
  const T one = 1, zero = 0;
  auto device = [&] {
    if constexpr (sizeof(T) == 8)
      cublasDgemm(h, CUBLAS_OP_N, CUBLAS_OP_N, n, n, n, &one, da, n, db, n, &zero, dc, n);
    else
      cublasSgemm(h, CUBLAS_OP_N, CUBLAS_OP_N, n, n, n, &one, da, n, db, n, &zero, dc, n);
    cudaDeviceSynchronize();
  };
  device();  // first call compiles CLBlast's kernels: not timed
  std::vector<double> dev, cpu;
  for (int r = 0; r < reps; ++r) {
    if (r % 2 == 0) {
      dev.push_back(ms(device));
      cpu.push_back(ms([&] { naive_gemm(n, a.data(), b.data(), c.data()); }));
    } else {
      cpu.push_back(ms([&] { naive_gemm(n, a.data(), b.data(), c.data()); }));
      dev.push_back(ms(device));
    }
  }
  std::printf("%cgemm  n=%-4d CLBlast %8.3f ms   naive loop %8.3f ms   loop/CLBlast %6.2f\n", sizeof(T) == 8 ? 'D' : 'S',
              n, median(dev), median(cpu), median(cpu) / median(dev));
  cudaFree(da);
  cudaFree(db);
  cudaFree(dc);
}

// n transforms of length n (an n x n batch), out of place.
void bench_fft(int n, int reps) {
  const size_t count = static_cast<size_t>(n) * n;
  std::vector<std::complex<double>> x(count), y(count);
  for (size_t i = 0; i < count; ++i) x[i] = {std::cos(0.01 * i), std::sin(0.02 * i)};
  cufftDoubleComplex *dx, *dy;
  cudaMalloc(&dx, count * sizeof(cufftDoubleComplex));
  cudaMalloc(&dy, count * sizeof(cufftDoubleComplex));
  cudaMemcpy(dx, x.data(), count * sizeof(cufftDoubleComplex), cudaMemcpyHostToDevice);
  cufftHandle plan;
  cufftPlan1d(&plan, n, CUFFT_Z2Z, n);
  fftw_plan cpu_plan = fftw_plan_many_dft(1, &n, n, reinterpret_cast<fftw_complex*>(x.data()), nullptr, 1, n,
                                          reinterpret_cast<fftw_complex*>(y.data()), nullptr, 1, n, FFTW_FORWARD,
                                          FFTW_ESTIMATE);
  auto device = [&] {
    cufftExecZ2Z(plan, dx, dy, CUFFT_FORWARD);
    cudaDeviceSynchronize();
  };
  device();  // first call bakes the clFFT plan: not timed
  std::vector<double> dev, cpu;
  for (int r = 0; r < reps; ++r) {
    if (r % 2 == 0) {
      dev.push_back(ms(device));
      cpu.push_back(ms([&] { fftw_execute(cpu_plan); }));
    } else {
      cpu.push_back(ms([&] { fftw_execute(cpu_plan); }));
      dev.push_back(ms(device));
    }
  }
  std::printf("Z2Z    %dx%-4d clFFT   %8.3f ms   FFTW       %8.3f ms   FFTW/clFFT   %6.2f\n", n, n, median(dev),
              median(cpu), median(cpu) / median(dev));
  fftw_destroy_plan(cpu_plan);
  cufftDestroy(plan);
  cudaFree(dx);
  cudaFree(dy);
}
}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  cublasHandle_t h;
  if (cublasCreate(&h) != CUBLAS_STATUS_SUCCESS) {
    std::fprintf(stderr, "no OpenCL device: %s\n", gc2cl::library_error_detail());
    return 77;
  }
  std::printf("median of %d runs each, alternating order\n", reps);
  for (int n : {64, 128, 256}) bench_gemm<double>(h, n, reps);
  for (int n : {64, 128, 256}) bench_gemm<float>(h, n, reps);
  for (int n : {64, 128, 256}) bench_fft(n, reps);
  cublasDestroy(h);
  return 0;
}
