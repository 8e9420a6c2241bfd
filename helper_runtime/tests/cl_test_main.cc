// Catch2 main for the OpenCL tests: exits 77 (CTest: skipped) when no OpenCL platform exists,
// except when Catch only lists tests (catch_discover_tests runs that at build time).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <CL/cl.h>

#include <cstdio>
#include <cstring>

#include "opencl_helper.h"

int main(int argc, char** argv) {
  bool listing = false;
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--list", 6) == 0) listing = true;
  if (!listing) {
    cl_uint platforms = 0;
    if (clGetPlatformIDs(0, nullptr, &platforms) != CL_SUCCESS || platforms == 0) {
      std::fprintf(stderr, "no OpenCL platform: skipping\n");
      return 77;
    }
  }
  gc2cl::add_kernel_search_dir(GC2CL_TEST_KERNEL_DIR);
  return Catch::Session().run(argc, argv);
}
