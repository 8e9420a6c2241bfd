// MWErrorCodeUtils.hpp (gc2cl host emulation): GPU Coder's error checks. On failure they print the
// error name, its text, the location and gc2cl's OpenCL detail to stderr, then exit(EXIT_FAILURE).
#ifndef GC2CL_MW_ERROR_CODE_UTILS_HPP
#define GC2CL_MW_ERROR_CODE_UTILS_HPP

#include <cstdio>
#include <cstdlib>

#include "opencl_helper.h"

inline void raiseCudaError(int errCode, const char* file, unsigned int line, const char* errName,
                           const char* errString) {
  const char* detail = gc2cl::last_error_detail();
  std::fprintf(stderr, "%s:%u: CUDA error %d (%s): %s%s%s\n", file ? file : "?", line, errCode,
               errName ? errName : "?", errString ? errString : "?", (detail && *detail) ? "\n  " : "",
               (detail && *detail) ? detail : "");
  std::fflush(stderr);
  std::exit(EXIT_FAILURE);
}

inline void raiseCudaError(cudaError_t errCode, const char* file, unsigned int line) {
  raiseCudaError(static_cast<int>(errCode), file, line, cudaGetErrorName(errCode),
                 cudaGetErrorString(errCode));
}

inline void checkCudaError(cudaError_t errCode, const char* file, unsigned int line) {
  if (errCode != cudaSuccess) raiseCudaError(errCode, file, line);
}

#endif  // GC2CL_MW_ERROR_CODE_UTILS_HPP
