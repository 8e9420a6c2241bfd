// Run with GC2CL_PROFILE=1 by CTest: three launches, one copy each way; the summary printed at
// exit must list them (matched by the test's PASS_REGULAR_EXPRESSION). Exits 77 without OpenCL.
#include <cstdio>

#include "exit_test_program.h"

int main() {
  if (const int started = exit_test::start_runtime()) return started;
  static const gc2cl::ProgramRef program{"test_kernels.cl", nullptr};
  double host[exit_test::k_count];
  double* gpu = exit_test::device_ramp(host);
  if (!gpu) return 1;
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
