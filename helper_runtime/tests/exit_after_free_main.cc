// A process whose last launch is still queued when it frees its buffers and exits, as GPU Coder's
// entry points do when their final copy is empty. PoCL compiles a kernel's work-group function
// when the kernel first runs; run after exit() has destroyed the compiler's lazily created
// statics, that compile crashed (GC2CL_PROFILE=1 drains the queue at exit, so it always did).
// cudaFree waits for the queued work, as CUDA's may, so nothing is left to run at exit.
// A fresh PoCL cache (emptied at each start) makes the compile happen. Exits 77 without OpenCL.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "exit_test_program.h"

int main() {
  const std::string cache = GC2CL_TEST_POCL_CACHE_DIR;
  if (std::system(("rm -rf '" + cache + "' && mkdir -p '" + cache + "'").c_str()) != 0) return 1;
  setenv("POCL_CACHE_DIR", cache.c_str(), 1);
  if (const int started = exit_test::start_runtime()) return started;
  static const gc2cl::ProgramRef program{"test_kernels.cl", nullptr};
  double host[exit_test::k_count];
  double* gpu = exit_test::device_ramp(host);
  if (!gpu) return 1;
  // A first launch, waited for: the compiler has run once in this process.
  gc2cl::launch(program, "scale", dim3(2U), dim3(128U),
                {gc2cl::global_arg(gpu), gc2cl::scalar_arg<double>(2.0), gc2cl::scalar_arg<int>(256)});
  cudaDeviceSynchronize();
  // Another kernel, left queued: its work-group function is compiled when it runs.
  gc2cl::launch(program, "busy", dim3(2U), dim3(128U),
                {gc2cl::global_arg(gpu), gc2cl::scalar_arg<int>(1000)});
  const cudaError_t freed = cudaFree(gpu);
  if (freed != cudaSuccess || cudaGetLastError() != cudaSuccess) {
    std::fprintf(stderr, "FAILED: %s\n", gc2cl::last_error_detail());
    return 1;
  }
  return 0;  // the profile summary, listing both kernels, is printed by the runtime's exit handler
}
