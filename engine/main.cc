// gc2cl: retargets GPU Coder CUDA exports to OpenCL. The command line (cli/cli.h) parses the
// arguments and calls the library; this file only tunes the allocator, serves as the OpenCL build
// worker when started as one, and is the one place an unexpected exception is caught.
#include <exception>
#include <iostream>  // defines __GLIBC__ on glibc, before the test below
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "cli/cli.h"
#include "pipeline/cl_worker_pool.h"
#include "pipeline/translate.h"

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // Big blocks (a scan's token array, each phase's document text) come from the heap and are
  // reused there, instead of a fresh mmap() each whose pages all fault in again: 60 of a small
  // export's 520 page faults (~8% of its time on a paravirtualised machine), and 13% of a 1 M-line
  // export's time. glibc still maps memory should the heap be unable to grow.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  // Not a command: the OpenCL build worker that translate and verify start (cl_build_worker.h).
  if (const int rc = gc2cl_serve_as_cl_worker(argc, argv); rc >= 0) return rc;
  try {
    return gc2cl::cli::run_cli(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "gc2cl: internal error: " << e.what() << "\n";
    return gc2cl::k_exit_invalid;
  }
}
