// MWCUBLASUtils.hpp for the CPU reference: the process-wide cuBLAS handle GPU Coder's code uses,
// over the reference's cublas_v2.h (helper_runtime/include's contract: created once, the pointer
// mode set at every cublasEnsureInitialization).
#ifndef GC2CL_REFERENCE_MW_CUBLAS_UTILS_HPP
#define GC2CL_REFERENCE_MW_CUBLAS_UTILS_HPP
#define GC2CL_MW_CUBLAS_UTILS_HPP  // helper_runtime/include's version must not follow

#include "cublas_v2.h"

namespace gc2cl_ref {
inline cublasHandle_t g_cublas_handle = nullptr;
}  // namespace gc2cl_ref

inline cublasHandle_t getCublasGlobalHandle() { return gc2cl_ref::g_cublas_handle; }
inline void cublasEnsureInitialization(cublasPointerMode_t pointerMode) {
  if (gc2cl_ref::g_cublas_handle == nullptr) cublasCreate(&gc2cl_ref::g_cublas_handle);
  cublasSetPointerMode(gc2cl_ref::g_cublas_handle, pointerMode);
}
inline void cublasEnsureDestruction() {
  if (gc2cl_ref::g_cublas_handle != nullptr) cublasDestroy(gc2cl_ref::g_cublas_handle);
  gc2cl_ref::g_cublas_handle = nullptr;
}

#endif  // GC2CL_REFERENCE_MW_CUBLAS_UTILS_HPP
