// The one Catch2 main every unit-test executable links. A test that translates with
// verification starts this executable as its OpenCL build worker (engine/pipeline/
// cl_worker_pool.h); executables that link the pool define the hook, others leave it null.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

extern "C" int gc2cl_serve_as_cl_worker(int argc, char** argv) __attribute__((weak));

int main(int argc, char** argv) {
  if (gc2cl_serve_as_cl_worker != nullptr) {
    if (const int rc = gc2cl_serve_as_cl_worker(argc, argv); rc >= 0) return rc;
  }
  return Catch::Session().run(argc, argv);
}
