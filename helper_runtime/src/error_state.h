// The per-thread "last error" of the CUDA runtime model (cudaGetLastError) and the text behind it
// (gc2cl::last_error_detail: OpenCL error names, what failed, build logs).
#ifndef GC2CL_RUNTIME_ERROR_STATE_H
#define GC2CL_RUNTIME_ERROR_STATE_H

#include <string>

#include "opencl_helper.h"

namespace gc2cl {

// Records `code` (if not cudaSuccess) with its detail; returns `code` so callers can
// `return fail(cudaErrorInvalidValue, "...");`.
cudaError_t fail(cudaError_t code, const std::string& detail);
cudaError_t take_last_error();
cudaError_t peek_last_error();
void reset_error_state();

// For a call that retries after a failure: the state before the first try, restored when the
// retry is taken so that only the final outcome is recorded.
struct ErrorSnapshot {
  cudaError_t code = cudaSuccess;
  std::string detail;
};
ErrorSnapshot save_error_state();
void restore_error_state(const ErrorSnapshot& snapshot);

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_ERROR_STATE_H
