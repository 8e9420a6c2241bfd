// MWErrorCodeUtils.hpp (gc2cl host emulation): what GPU Coder's own header declares and nothing
// more, the library status names its generated checks print (int codes, as generated code passes
// them). The checks themselves (checkCudaError, raiseCudaError, gpuThrowError, cublasCheck, ...)
// are generated into the export's .cu files (static, or in its *_mexutil.cu): defining them here
// would clash with those ("declared 'extern' and later 'static'", redefinitions).
#ifndef GC2CL_MW_ERROR_CODE_UTILS_HPP
#define GC2CL_MW_ERROR_CODE_UTILS_HPP

#include "cublas_v2.h"
#include "cufft.h"
#include "cusolverDn.h"

inline void cublasGetErrorName(int errCode, const char** errName) {
  cublasGetErrorName(static_cast<cublasStatus_t>(errCode), errName);
}
inline void cublasGetErrorString(int errCode, const char** errString) {
  cublasGetErrorString(static_cast<cublasStatus_t>(errCode), errString);
}
inline void cusolverGetErrorName(int errCode, const char** errName) {
  cusolverGetErrorName(static_cast<cusolverStatus_t>(errCode), errName);
}
inline void cusolverGetErrorString(int errCode, const char** errString) {
  cusolverGetErrorString(static_cast<cusolverStatus_t>(errCode), errString);
}
inline void cufftGetErrorName(int errCode, const char** errName) {
  cufftGetErrorName(static_cast<cufftResult>(errCode), errName);
}
inline void cufftGetErrorString(int errCode, const char** errString) {
  cufftGetErrorString(static_cast<cufftResult>(errCode), errString);
}

#endif  // GC2CL_MW_ERROR_CODE_UTILS_HPP
