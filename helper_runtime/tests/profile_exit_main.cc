// Run with GC2CL_PROFILE=1 by CTest: three launches, one copy each way; the summary printed at
// exit must list them (matched by the test's PASS_REGULAR_EXPRESSION). Exits 77 without OpenCL.
#include <cstdio>

#include "opencl_helper.h"

int main() {
  gc2cl::add_kernel_search_dir(GC2CL_TEST_KERNEL_DIR);
  if (gc2cl::initialize() == cudaErrorNoDevice) {
    std::fprintf(stderr, "no OpenCL platform: skipping\n");
    return 77;
  }
  static const gc2cl::ProgramRef program{"test_kernels.cl", nullptr};
  double host[256];
  for (int i = 0; i < 256; ++i) host[i] = i;
  double* gpu = nullptr;
  if (cudaMalloc(&gpu, sizeof host) != cudaSuccess) return 1;
  cudaMemcpy(gpu, host, sizeof host, cudaMemcpyHostToDevice);
  for (int k = 0; k < 3; ++k) {
    gc2cl::launch(program, "scale", dim3(2U), dim3(128U),
                  {gc2cl::global_arg(gpu), gc2cl::scalar_arg<double>(2.0), gc2cl::scalar_arg<int>(256)});
  }
  cudaMemcpy(host, gpu, sizeof host, cudaMemcpyDeviceToHost);
  cudaFree(gpu);
  if (cudaGetLastError() != cudaSuccess || host[3] != 24.0) {
    std::fprintf(stderr, "FAILED: %s\n", gc2cl::last_error_detail());
    return 1;
  }
  return 0;  // the summary is printed by the runtime's exit handler
}
