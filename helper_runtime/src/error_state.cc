#include "error_state.h"

namespace gc2cl {
namespace {
thread_local cudaError_t t_last_error = cudaSuccess;
thread_local std::string t_detail;
}  // namespace

cudaError_t fail(cudaError_t code, const std::string& detail) {
  if (code != cudaSuccess) {
    t_last_error = code;
    t_detail = std::string(cudaGetErrorName(code)) + ": " + detail;
  }
  return code;
}

cudaError_t take_last_error() {
  const cudaError_t e = t_last_error;
  t_last_error = cudaSuccess;
  return e;
}

cudaError_t peek_last_error() { return t_last_error; }

void reset_error_state() {
  t_last_error = cudaSuccess;
  t_detail.clear();
}

ErrorSnapshot save_error_state() { return {t_last_error, t_detail}; }

void restore_error_state(const ErrorSnapshot& snapshot) {
  t_last_error = snapshot.code;
  t_detail = snapshot.detail;
}

const char* last_error_detail() { return t_detail.c_str(); }

}  // namespace gc2cl
