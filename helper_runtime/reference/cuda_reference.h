// cuda_reference.h: CUDA on the CPU, for `gc2cl verify`'s reference build of an export's own .cu
// sources (each compiled with `-include cuda_reference.h` after the cuda-cpu-reference ruleset has
// rewritten launches and __shared__). Device memory is host memory, a launch runs block by block
// (reference_launch.h), device functions are reference_device.h. It also stands in for
// opencl_helper.h, so helper_runtime/include's MathWorks headers (launch-parameter choosers, memory
// and error utilities) compile here unchanged: the reference runs the very choosers a translation
// links.
#ifndef GC2CL_CUDA_REFERENCE_H
#define GC2CL_CUDA_REFERENCE_H
#define GC2CL_OPENCL_HELPER_H  // this header replaces opencl_helper.h for the MathWorks headers

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>

#include "gc2cl_cuda_std_headers.h"  // helper_runtime/include: what nvcc brings into every .cu
#include "reference_launch.h"

// ---- execution-space qualifiers and builtins --------------------------------------------------
#define __global__
#define __device__
#define __host__
#define __constant__
#define __forceinline__ inline
#define __noinline__
#define __restrict__ __restrict
#define __launch_bounds__(...)
#define threadIdx (::gc2cl_ref::g_now.thread_idx)
#define blockIdx (::gc2cl_ref::g_now.block_idx)
#define blockDim (::gc2cl_ref::g_now.block)
#define gridDim (::gc2cl_ref::g_now.grid)
#define warpSize 32

// ---- vector types (GPU Coder's 64-bit shuffles go through int2) ---------------------------------
#define GC2CL_REF_VECTOR(T, name)                        \
  struct name##2 { T x, y; };                            \
  struct name##3 { T x, y, z; };                         \
  struct alignas(4 * sizeof(T)) name##4 { T x, y, z, w; }; \
  inline name##2 make_##name##2(T x, T y) { return {x, y}; } \
  inline name##3 make_##name##3(T x, T y, T z) { return {x, y, z}; } \
  inline name##4 make_##name##4(T x, T y, T z, T w) { return {x, y, z, w}; }
GC2CL_REF_VECTOR(int, int)
GC2CL_REF_VECTOR(float, float)
GC2CL_REF_VECTOR(double, double)
GC2CL_REF_VECTOR(long long, longlong)
#undef GC2CL_REF_VECTOR
struct uint2 { unsigned int x, y; };
struct alignas(16) uint4 { unsigned int x, y, z, w; };
inline uint2 make_uint2(unsigned int x, unsigned int y) { return {x, y}; }
inline uint3 make_uint3(unsigned int x, unsigned int y, unsigned int z) { return {x, y, z}; }

// ---- runtime API: device memory is host memory -----------------------------------------------
enum cudaError {
  cudaSuccess = 0,
  cudaErrorInvalidValue = 1,
  cudaErrorMemoryAllocation = 2,
  cudaErrorInitializationError = 3,
  cudaErrorCudartUnloading = 4,
  cudaErrorInvalidConfiguration = 9,
  cudaErrorInvalidDeviceFunction = 98,
  cudaErrorNotSupported = 801,
  cudaErrorUnknown = 999
};
typedef enum cudaError cudaError_t;
enum cudaMemcpyKind {
  cudaMemcpyHostToHost = 0,
  cudaMemcpyHostToDevice = 1,
  cudaMemcpyDeviceToHost = 2,
  cudaMemcpyDeviceToDevice = 3,
  cudaMemcpyDefault = 4
};
enum : unsigned int { cudaMemAttachGlobal = 0x01U, cudaMemAttachHost = 0x02U };
struct CUstream_st;
struct CUevent_st {
  int unused;
};
typedef CUstream_st* cudaStream_t;
typedef CUevent_st* cudaEvent_t;
enum cudaFuncCache { cudaFuncCachePreferNone = 0, cudaFuncCachePreferShared = 1, cudaFuncCachePreferL1 = 2 };

namespace gc2cl_ref {
inline cudaError_t g_last_error = cudaSuccess;
inline cudaError_t set_error(cudaError_t e) {
  if (e != cudaSuccess) g_last_error = e;
  return e;
}
// CUDA refuses a launch with an empty grid or block, or more than 1024 threads per block.
inline bool record_launch_error(dim3 grid, dim3 block) {
  const unsigned long long threads = 1ULL * block.x * block.y * block.z;
  if (grid.x == 0 || grid.y == 0 || grid.z == 0 || threads == 0 || threads > 1024ULL ||
      block.z > 64U || grid.y > 65535U || grid.z > 65535U) {
    g_last_error = cudaErrorInvalidConfiguration;
    return true;
  }
  return false;
}
}  // namespace gc2cl_ref

inline cudaError_t cudaGetLastError() {
  const cudaError_t e = gc2cl_ref::g_last_error;
  gc2cl_ref::g_last_error = cudaSuccess;
  return e;
}
inline cudaError_t cudaPeekAtLastError() { return gc2cl_ref::g_last_error; }
inline const char* cudaGetErrorName(cudaError_t e) {
  switch (e) {
    case cudaSuccess: return "cudaSuccess";
    case cudaErrorInvalidValue: return "cudaErrorInvalidValue";
    case cudaErrorMemoryAllocation: return "cudaErrorMemoryAllocation";
    case cudaErrorInvalidConfiguration: return "cudaErrorInvalidConfiguration";
    default: return "cudaErrorUnknown";
  }
}
inline const char* cudaGetErrorString(cudaError_t e) { return cudaGetErrorName(e); }

// Device memory starts as GC2CL_REF_POISON's byte (default 0): verify runs the reference with two
// different bytes, so an output element that depends on memory the device never wrote is seen
// as undefined instead of being compared.
namespace gc2cl_ref {
// Device allocations (start -> bytes), so copies are checked as CUDA checks them: a range outside
// every allocation is cudaErrorInvalidValue and copies nothing (a negative size computed from an
// input must not crash the reference where CUDA returns an error).
inline std::map<std::uintptr_t, std::size_t>& allocations() {
  static std::map<std::uintptr_t, std::size_t> table;
  return table;
}
inline bool is_device(const void* p) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  auto it = allocations().upper_bound(a);
  if (it == allocations().begin()) return false;
  --it;
  return a < it->first + it->second || (a == it->first);
}
inline bool device_range_ok(const void* p, std::size_t bytes) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  auto it = allocations().upper_bound(a);
  if (it == allocations().begin()) return false;
  --it;
  return a >= it->first && bytes <= it->second && a - it->first <= it->second - bytes;
}
}  // namespace gc2cl_ref

inline cudaError_t cudaMalloc(void** p, std::size_t bytes) {
  static const int poison = [] {
    const char* v = std::getenv("GC2CL_REF_POISON");
    return v != nullptr ? std::atoi(v) & 0xff : 0;
  }();
  *p = std::malloc(bytes == 0 ? 1 : bytes);
  if (*p == nullptr) return gc2cl_ref::set_error(cudaErrorMemoryAllocation);
  std::memset(*p, poison, bytes);
  gc2cl_ref::allocations()[reinterpret_cast<std::uintptr_t>(*p)] = bytes;
  return cudaSuccess;
}
template <class T>
cudaError_t cudaMalloc(T** p, std::size_t bytes) {
  return cudaMalloc(reinterpret_cast<void**>(p), bytes);
}
template <class T>
cudaError_t cudaMallocManaged(T** p, std::size_t bytes, unsigned = cudaMemAttachGlobal) {
  return cudaMalloc(reinterpret_cast<void**>(p), bytes);
}
template <class T>
cudaError_t cudaMallocHost(T** p, std::size_t bytes) {
  return cudaMalloc(reinterpret_cast<void**>(p), bytes);
}
template <class T>
cudaError_t cudaHostAlloc(T** p, std::size_t bytes, unsigned) {
  return cudaMalloc(reinterpret_cast<void**>(p), bytes);
}
inline cudaError_t cudaFree(void* p) {
  gc2cl_ref::allocations().erase(reinterpret_cast<std::uintptr_t>(p));
  std::free(p);
  return cudaSuccess;
}
inline cudaError_t cudaFreeHost(void* p) { std::free(p); return cudaSuccess; }
inline cudaError_t cudaMemcpy(void* dst, const void* src, std::size_t bytes, cudaMemcpyKind kind) {
  if (bytes == 0) return cudaSuccess;
  const bool dst_device = kind == cudaMemcpyHostToDevice || kind == cudaMemcpyDeviceToDevice ||
                          (kind == cudaMemcpyDefault && gc2cl_ref::is_device(dst));
  const bool src_device = kind == cudaMemcpyDeviceToHost || kind == cudaMemcpyDeviceToDevice ||
                          (kind == cudaMemcpyDefault && gc2cl_ref::is_device(src));
  if ((dst_device && !gc2cl_ref::device_range_ok(dst, bytes)) ||
      (src_device && !gc2cl_ref::device_range_ok(src, bytes))) {
    return gc2cl_ref::set_error(cudaErrorInvalidValue);
  }
  std::memmove(dst, src, bytes);
  return cudaSuccess;
}
inline cudaError_t cudaMemcpyAsync(void* dst, const void* src, std::size_t bytes, cudaMemcpyKind k,
                                   cudaStream_t = nullptr) {
  return cudaMemcpy(dst, src, bytes, k);
}
inline cudaError_t cudaMemset(void* p, int value, std::size_t bytes) {
  if (bytes == 0) return cudaSuccess;
  if (!gc2cl_ref::device_range_ok(p, bytes)) return gc2cl_ref::set_error(cudaErrorInvalidValue);
  std::memset(p, value, bytes);
  return cudaSuccess;
}
inline cudaError_t cudaMemsetAsync(void* p, int value, std::size_t bytes, cudaStream_t = nullptr) {
  return cudaMemset(p, value, bytes);
}
template <class T>
cudaError_t cudaMemcpyToSymbol(T& symbol, const void* src, std::size_t bytes, std::size_t offset = 0,
                               cudaMemcpyKind = cudaMemcpyHostToDevice) {
  std::memcpy(reinterpret_cast<char*>(&symbol) + offset, src, bytes);
  return cudaSuccess;
}
template <class T>
cudaError_t cudaMemcpyFromSymbol(void* dst, const T& symbol, std::size_t bytes, std::size_t offset = 0,
                                 cudaMemcpyKind = cudaMemcpyDeviceToHost) {
  std::memcpy(dst, reinterpret_cast<const char*>(&symbol) + offset, bytes);
  return cudaSuccess;
}
inline cudaError_t cudaDeviceSynchronize() { return cudaSuccess; }
inline cudaError_t cudaDeviceReset() { return cudaSuccess; }
inline cudaError_t cudaSetDevice(int) { return cudaSuccess; }
inline cudaError_t cudaGetDevice(int* d) { *d = 0; return cudaSuccess; }
inline cudaError_t cudaGetDeviceCount(int* n) { *n = 1; return cudaSuccess; }
inline cudaError_t cudaStreamCreate(cudaStream_t* s) { *s = nullptr; return cudaSuccess; }
inline cudaError_t cudaStreamDestroy(cudaStream_t) { return cudaSuccess; }
inline cudaError_t cudaStreamSynchronize(cudaStream_t) { return cudaSuccess; }
inline cudaError_t cudaEventCreate(cudaEvent_t* e) { *e = new CUevent_st{0}; return cudaSuccess; }
inline cudaError_t cudaEventDestroy(cudaEvent_t e) { delete e; return cudaSuccess; }
inline cudaError_t cudaEventRecord(cudaEvent_t, cudaStream_t = nullptr) { return cudaSuccess; }
inline cudaError_t cudaEventSynchronize(cudaEvent_t) { return cudaSuccess; }
inline cudaError_t cudaEventElapsedTime(float* ms, cudaEvent_t, cudaEvent_t) { *ms = 0.0f; return cudaSuccess; }
template <class F>
cudaError_t cudaFuncSetCacheConfig(F, cudaFuncCache) { return cudaSuccess; }

// What the MathWorks headers of helper_runtime/include ask of opencl_helper.h.
namespace gc2cl {
inline cudaError_t initialize() { return cudaSuccess; }
inline const char* last_error_detail() { return ""; }
}  // namespace gc2cl

#include "reference_device.h"

// After a kernel's body, for kernels that need barriers (rules/kernels/cooperative.yaml).
#define GC2CL_REF_COOPERATIVE(kernel) \
  static const bool gc2cl_ref_cooperative_##kernel = ::gc2cl_ref::mark_cooperative(#kernel);

#endif  // GC2CL_CUDA_REFERENCE_H
