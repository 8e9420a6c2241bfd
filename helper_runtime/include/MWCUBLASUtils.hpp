// MWCUBLASUtils.hpp (gc2cl host emulation): the process-wide cuBLAS handle GPU Coder's code uses.
// cublasEnsureInitialization creates it once and sets the pointer mode; cublasEnsureDestruction
// destroys it. Implemented in gc2cl::blas (mw_cublas_utils.cc).
#ifndef GC2CL_MW_CUBLAS_UTILS_HPP
#define GC2CL_MW_CUBLAS_UTILS_HPP

#include "cublas_v2.h"

cublasHandle_t getCublasGlobalHandle();
void cublasEnsureInitialization(cublasPointerMode_t pointerMode);
void cublasEnsureDestruction();

#endif  // GC2CL_MW_CUBLAS_UTILS_HPP
