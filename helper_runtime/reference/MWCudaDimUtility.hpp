// MWCudaDimUtility.hpp for the CPU reference: GPU Coder's device index helpers over the running
// thread's builtins (same definitions as helper_runtime/device/gc2cl_device.h, in C++).
#ifndef GC2CL_REFERENCE_MW_CUDA_DIM_UTILITY_HPP
#define GC2CL_REFERENCE_MW_CUDA_DIM_UTILITY_HPP
#define GC2CL_MW_CUDA_DIM_UTILITY_HPP  // helper_runtime/include's host version must not follow

#include "cuda_reference.h"
#include "math_constants.h"  // MathWorks' header brings CUDART_NAN & co. with it

#define MW_GC_DEVICE
#define MW_GC_INLINE inline
#define GPUCODER_INT32 int
#define GPUCODER_UINT32 unsigned int
#define GPUCODER_UINT64 unsigned long long
#define GPUCODER_BOOL bool

inline int mwGetThreadsPerBlock() { return static_cast<int>(blockDim.x * blockDim.y * blockDim.z); }
inline int mwGetBlocksPerGrid() { return static_cast<int>(gridDim.x * gridDim.y * gridDim.z); }
inline unsigned long long mwGetTotalThreadsLaunched() {
  return static_cast<unsigned long long>(blockDim.x * blockDim.y * blockDim.z) *
         (1ULL * gridDim.x * gridDim.y * gridDim.z);
}
inline unsigned long long gc2cl_ref_linear_block() {
  return blockIdx.x + 1ULL * gridDim.x * (blockIdx.y + 1ULL * gridDim.y * blockIdx.z);
}
inline int mwGetBlockIndex() { return static_cast<int>(gc2cl_ref_linear_block()); }
inline int mwGetThreadIndexWithinBlock() {
  return static_cast<int>(threadIdx.x + blockDim.x * (threadIdx.y + blockDim.y * threadIdx.z));
}
inline unsigned long long mwGetGlobalThreadIndex() {
  return gc2cl_ref_linear_block() * (1ULL * blockDim.x * blockDim.y * blockDim.z) +
         static_cast<unsigned long long>(mwGetThreadIndexWithinBlock());
}
inline int mwGetGlobalThreadIndexInXDimension() { return static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x); }
inline int mwGetGlobalThreadIndexInYDimension() { return static_cast<int>(blockIdx.y * blockDim.y + threadIdx.y); }
inline int mwGetGlobalThreadIndexInZDimension() { return static_cast<int>(blockIdx.z * blockDim.z + threadIdx.z); }
inline int mwIsLastBlock() {
  return blockIdx.x == gridDim.x - 1 && blockIdx.y == gridDim.y - 1 && blockIdx.z == gridDim.z - 1;
}
template <class T>
T mwGpuSign(T x) { return x > T(0) ? T(1) : (x < T(0) ? T(-1) : x); }

#endif  // GC2CL_REFERENCE_MW_CUDA_DIM_UTILITY_HPP
