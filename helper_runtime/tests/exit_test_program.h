// Shared by the small programs CTest runs to check what the runtime does at process exit: start
// the runtime (77, CTest's skip code, without an OpenCL platform) and put a ramp on the device.
#ifndef GC2CL_RUNTIME_TESTS_EXIT_TEST_PROGRAM_H
#define GC2CL_RUNTIME_TESTS_EXIT_TEST_PROGRAM_H

#include <cstdio>

#include "opencl_helper.h"

namespace exit_test {

constexpr int k_skip = 77;
constexpr int k_count = 256;

// 0 once the runtime is up, k_skip without an OpenCL platform, 1 on any other failure.
inline int start_runtime() {
  gc2cl::add_kernel_search_dir(GC2CL_TEST_KERNEL_DIR);
  const cudaError_t e = gc2cl::initialize();
  if (e == cudaErrorNoDevice) {
    std::fprintf(stderr, "no OpenCL platform: skipping\n");
    return k_skip;
  }
  return e == cudaSuccess ? 0 : 1;
}

// host[i] = i, copied into a new device array of k_count doubles; nullptr on failure.
inline double* device_ramp(double (&host)[k_count]) {
  for (int i = 0; i < k_count; ++i) host[i] = i;
  double* gpu = nullptr;
  if (cudaMalloc(&gpu, sizeof host) != cudaSuccess) return nullptr;
  if (cudaMemcpy(gpu, host, sizeof host, cudaMemcpyHostToDevice) != cudaSuccess) return nullptr;
  return gpu;
}

}  // namespace exit_test

#endif  // GC2CL_RUNTIME_TESTS_EXIT_TEST_PROGRAM_H
