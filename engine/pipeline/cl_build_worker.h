// `gc2cl __cl-build-worker`: the process that runs OpenCL builds for verification. PoCL runs
// clang inside the process that calls clBuildProgram, so a hostile kernel (an expression of
// 200,000 terms overflows clang's stack) would kill gc2cl itself; in a worker it kills only the
// worker, and gc2cl reports that build as failed (cl_worker_pool.h).
//
// Protocol on fd 3 (frames, frame_stream.h): the worker first sends "gc2cl-cl-worker 1",
// "ready", "unavailable" or "nomatch" (the --device selector, its one argument, names no device),
// the reason it is unavailable, the device name and the device
// identity; then, for each request (build options, OpenCL C text), "ok" or "fail" and the build
// log. It exits when fd 3 closes.
#pragma once

namespace gc2cl {

inline constexpr const char* k_cl_worker_command = "__cl-build-worker";
inline constexpr const char* k_cl_worker_hello = "gc2cl-cl-worker 1";

// The worker's main loop; returns the process's exit status.
//
// Fault injection for the tests (like GC2CL_FAULT_WRITE_AFTER): GC2CL_FAULT_CL_BUILD=crash:TEXT
// makes the worker die of SIGSEGV, hang:TEXT makes it hang, on a build whose source holds TEXT.
// Only the worker reads it; it simulates a compiler crash, it does not make PoCL crash.
int run_cl_build_worker(const char* device_selector = "");

}  // namespace gc2cl
