// MWCUBLASUtils.hpp's global handle. In a file of its own: an export that ships its own
// MWCUBLASUtils.cpp links that one, and this archive member is then never pulled in.
#include <cstdio>
#include <cstdlib>

#include "MWCUBLASUtils.hpp"

namespace {
cublasHandle_t g_handle = nullptr;
}  // namespace

cublasHandle_t getCublasGlobalHandle() { return g_handle; }

void cublasEnsureInitialization(cublasPointerMode_t pointerMode) {
  if (!g_handle && cublasCreate(&g_handle) != CUBLAS_STATUS_SUCCESS) {
    // GPU Coder's version has no way to report this either; a null handle would fail every call.
    std::fprintf(stderr, "cublasEnsureInitialization: cublasCreate failed: %s\n", gc2cl::library_error_detail());
    std::exit(EXIT_FAILURE);
  }
  cublasSetPointerMode(g_handle, pointerMode);
}

void cublasEnsureDestruction() {
  if (g_handle) cublasDestroy(g_handle);
  g_handle = nullptr;
}
