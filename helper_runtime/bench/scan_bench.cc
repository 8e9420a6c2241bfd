// Thrust-utility benchmark (not a test). Scans: mwCallThrustScan1D and mwCallThrustScanNDEdge on
// the device, gc2cl's line kernel (one work-item per line, index order) against Boost.Compute's
// inclusive_scan (GC2CL_SCAN=boost, single lines only) and a host loop over the same data, at
// several sizes; repetitions alternate the two device strategies. Sorts: thrustSortImplWithIndex
// (Boost.Compute) against the host round trip it would otherwise take (copy out, std::stable_sort
// per line, copy back). Medians side by side. Device times include the call and
// cudaDeviceSynchronize.
//   gc2cl_scan_bench [repetitions]   (default 15)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <vector>

#include "MWScanUtility.h"
#include "MWSortWithIndexUtility.h"
#include "opencl_helper.h"

namespace {
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One timed device scan of `n` doubles in `lines` lines (1: mwCallThrustScan1D).
double device_ms(double* d, int n, int lines, bool boost) {
  setenv("GC2CL_SCAN", boost ? "boost" : "lines", 1);
  const auto t0 = Clock::now();
  if (lines == 1) {
    mwCallThrustScan1D(d, false, n);
  } else {
    mwCallThrustScanNDEdge(d, n / lines, false, n);
  }
  cudaDeviceSynchronize();
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 15;
  std::printf("%-10s %-7s %12s %12s %12s\n", "n", "lines", "kernel ms", "boost ms", "host ms");
  for (int n : {1000, 100000, 1000000, 4000000}) {
    std::vector<int> shapes{1};
    if (n / 1000 > 1) shapes.push_back(n / 1000);  // lines of 1,000 elements
    for (int lines : shapes) {
      std::vector<double> h(static_cast<std::size_t>(n), 1.0), out(h.size());
      double* d = nullptr;
      if (cudaMalloc(&d, sizeof(double) * h.size()) != cudaSuccess) return 1;
      std::vector<double> kernel, boost, host;
      for (int r = 0; r < reps; ++r) {
        for (int which = 0; which < 2; ++which) {
          const bool use_boost = (which + r) % 2 == 1;  // alternate which goes first
          cudaMemcpy(d, h.data(), sizeof(double) * h.size(), cudaMemcpyHostToDevice);
          cudaDeviceSynchronize();
          const double t = device_ms(d, n, lines, use_boost && lines == 1);
          (use_boost ? boost : kernel).push_back(t);
        }
        const auto t0 = Clock::now();
        const int len = n / lines;
        for (int l = 0; l < lines; ++l)
          std::partial_sum(h.begin() + l * len, h.begin() + (l + 1) * len, out.begin() + l * len);
        host.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
      // The result: the last run's, checked against the host loop (all ones: exact).
      std::vector<double> got(h.size());
      cudaMemcpy(got.data(), d, sizeof(double) * h.size(), cudaMemcpyDeviceToHost);
      const bool same = got == out;
      std::printf("%-10d %-7d %12.3f %12s %12.3f%s\n", n, lines, median(kernel),
                  lines == 1 ? std::to_string(median(boost)).c_str() : "-", median(host),
                  same ? "" : "  MISMATCH");
      cudaFree(d);
      if (!same) return 1;
    }
  }
  std::printf("\n%-10s %-7s %12s %12s\n", "n", "lines", "boost ms", "host trip ms");
  setenv("GC2CL_SORT", "boost", 1);  // the host trip is timed below by hand
  for (int n : {1000, 100000, 1000000}) {
    for (int lines : {1, n / 100}) {
      const int len = n / lines;
      const int dims[2] = {len, lines};
      std::vector<double> h(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) h[static_cast<std::size_t>(k)] = static_cast<double>((k * 7919) % 1000);
      double *d = nullptr, *di = nullptr;
      if (cudaMalloc(&d, sizeof(double) * h.size()) != cudaSuccess ||
          cudaMalloc(&di, sizeof(double) * h.size()) != cudaSuccess)
        return 1;
      std::vector<double> device, trip;
      for (int r = 0; r < reps; ++r) {
        cudaMemcpy(d, h.data(), sizeof(double) * h.size(), cudaMemcpyHostToDevice);
        cudaDeviceSynchronize();
        auto t0 = Clock::now();
        thrustSortImplWithIndex(d, di, 2, dims, 1, 'a', false);
        cudaDeviceSynchronize();
        device.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        cudaMemcpy(d, h.data(), sizeof(double) * h.size(), cudaMemcpyHostToDevice);
        cudaDeviceSynchronize();
        t0 = Clock::now();
        std::vector<double> v(h.size()), ind(h.size());
        cudaMemcpy(v.data(), d, sizeof(double) * v.size(), cudaMemcpyDeviceToHost);
        std::vector<int> order(static_cast<std::size_t>(len));
        for (int l = 0; l < lines; ++l) {
          std::iota(order.begin(), order.end(), 0);
          const double* base = v.data() + static_cast<std::size_t>(l) * static_cast<std::size_t>(len);
          std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return base[a] < base[b]; });
          for (int k = 0; k < len; ++k) ind[static_cast<std::size_t>(l * len + k)] = order[static_cast<std::size_t>(k)] + 1;
        }
        cudaMemcpy(di, ind.data(), sizeof(double) * ind.size(), cudaMemcpyHostToDevice);
        cudaDeviceSynchronize();
        trip.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
      std::printf("%-10d %-7d %12.3f %12.3f\n", n, lines, median(device), median(trip));
      cudaFree(d);
      cudaFree(di);
    }
  }
  return 0;
}
