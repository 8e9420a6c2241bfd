// reference_device.h: CUDA device functions for the CPU reference. The reference runs one thread at
// a time on one OS thread, so atomics are plain read-modify-writes; math is <cmath> (CUDA's device
// math is the C math library's, correctly rounded or within documented ULPs); intrinsics with
// reduced precision (__expf, __fdividef, ...) are given their exact counterparts, which is what the
// translation's OpenCL built-ins are compared against within the ULP bound.
#ifndef GC2CL_REFERENCE_DEVICE_H
#define GC2CL_REFERENCE_DEVICE_H

#include <cmath>
#include <cstdint>
#include <cstring>

#include "reference_launch.h"

// ---- barriers and warp primitives -------------------------------------------------------------
inline void __syncthreads() { gc2cl_ref::barrier(); }
inline int __syncthreads_count(int p) {
  (void)p;
  gc2cl_ref::fail("__syncthreads_count is not emulated");
}
inline void __syncwarp(unsigned = 0xffffffffu) { gc2cl_ref::warp_barrier(); }
inline void __threadfence() {}
inline void __threadfence_block() {}

namespace gc2cl_ref {
template <class T>
std::uint64_t to_slot(T v) {
  std::uint64_t s = 0;
  std::memcpy(&s, &v, sizeof(T));
  return s;
}
template <class T>
T from_slot(std::uint64_t s) {
  T v;
  std::memcpy(&v, &s, sizeof(T));
  return v;
}
template <class T>
T shuffle(T v, int width, int (*source)(int lane, int arg, int width), int arg) {
  static_assert(sizeof(T) <= 8, "shuffles of values wider than 64 bits are not emulated");
  const std::uint64_t got = warp_exchange(to_slot(v), [&](unsigned me, const std::vector<std::uint64_t>& s) {
    const unsigned warp = me / 32U * 32U;
    const int lane = static_cast<int>(me % 32U);
    const int from = source(lane, arg, width);
    const unsigned index = warp + static_cast<unsigned>(from);
    return index < s.size() ? s[index] : s[me];
  });
  return from_slot<T>(got);
}
inline bool lane_alive(unsigned i) { return g_cooperative->fibers[i].wait != Wait::Done; }
}  // namespace gc2cl_ref

// Lanes outside [0, width) of the caller's segment read their own value, as on CUDA.
template <class T>
T __shfl_down_sync(unsigned, T v, unsigned delta, int width = 32) {
  return gc2cl_ref::shuffle(v, width, [](int lane, int d, int w) {
    return lane % w + d < w ? lane + d : lane; }, static_cast<int>(delta));
}
template <class T>
T __shfl_up_sync(unsigned, T v, unsigned delta, int width = 32) {
  return gc2cl_ref::shuffle(v, width, [](int lane, int d, int w) {
    return lane % w - d >= 0 ? lane - d : lane; }, static_cast<int>(delta));
}
template <class T>
T __shfl_xor_sync(unsigned, T v, int mask, int width = 32) {
  return gc2cl_ref::shuffle(v, width, [](int lane, int m, int w) {
    return ((lane ^ m) / w == lane / w) ? (lane ^ m) : lane; }, mask);
}
template <class T>
T __shfl_sync(unsigned, T v, int src, int width = 32) {
  return gc2cl_ref::shuffle(v, width, [](int lane, int s, int w) {
    return lane / w * w + ((s % w) + w) % w; }, src);
}
inline unsigned __ballot_sync(unsigned mask, int predicate) {
  const std::uint64_t bits = gc2cl_ref::warp_exchange(
      predicate != 0 ? 1U : 0U, [](unsigned me, const std::vector<std::uint64_t>& s) {
        const unsigned warp = me / 32U * 32U;
        std::uint64_t b = 0;
        for (unsigned l = 0; l < 32U && warp + l < s.size(); ++l) {
          if (gc2cl_ref::lane_alive(warp + l) && s[warp + l] != 0) b |= std::uint64_t{1} << l;
        }
        return b;
      });
  return static_cast<unsigned>(bits) & mask;
}
inline int __any_sync(unsigned mask, int p) { return __ballot_sync(mask, p) != 0; }
inline int __all_sync(unsigned mask, int p) { return __ballot_sync(mask, p) == __ballot_sync(mask, 1); }
inline unsigned __activemask() { return __ballot_sync(0xffffffffu, 1); }

// ---- bit casts and counts ---------------------------------------------------------------------
template <class To, class From>
To gc2cl_ref_bits(From v) {
  static_assert(sizeof(To) == sizeof(From), "bit cast between types of different sizes");
  To t;
  std::memcpy(&t, &v, sizeof(To));
  return t;
}
inline long long __double_as_longlong(double x) { return gc2cl_ref_bits<long long>(x); }
inline double __longlong_as_double(long long x) { return gc2cl_ref_bits<double>(x); }
inline int __float_as_int(float x) { return gc2cl_ref_bits<int>(x); }
inline float __int_as_float(int x) { return gc2cl_ref_bits<float>(x); }
inline unsigned __float_as_uint(float x) { return gc2cl_ref_bits<unsigned>(x); }
inline float __uint_as_float(unsigned x) { return gc2cl_ref_bits<float>(x); }
inline int __popc(unsigned x) { return __builtin_popcount(x); }
inline int __popcll(unsigned long long x) { return __builtin_popcountll(x); }
inline int __clz(int x) { return x == 0 ? 32 : __builtin_clz(static_cast<unsigned>(x)); }
inline int __ffs(int x) { return __builtin_ffs(x); }

// ---- atomics: one thread runs at a time, so a read-modify-write is atomic ----------------------
template <class T, class V>
T atomicAdd(T* a, V v) { const T old = *a; *a = static_cast<T>(old + v); return old; }
template <class T, class V>
T atomicSub(T* a, V v) { const T old = *a; *a = static_cast<T>(old - v); return old; }
template <class T, class V>
T atomicExch(T* a, V v) { const T old = *a; *a = static_cast<T>(v); return old; }
template <class T, class V>
T atomicMin(T* a, V v) { const T old = *a; if (static_cast<T>(v) < old) *a = static_cast<T>(v); return old; }
template <class T, class V>
T atomicMax(T* a, V v) { const T old = *a; if (static_cast<T>(v) > old) *a = static_cast<T>(v); return old; }
template <class T, class V>
T atomicAnd(T* a, V v) { const T old = *a; *a = static_cast<T>(old & v); return old; }
template <class T, class V>
T atomicOr(T* a, V v) { const T old = *a; *a = static_cast<T>(old | v); return old; }
template <class T, class V>
T atomicXor(T* a, V v) { const T old = *a; *a = static_cast<T>(old ^ v); return old; }
template <class T, class C, class V>
T atomicCAS(T* a, C compare, V v) {
  const T old = *a;
  if (old == static_cast<T>(compare)) *a = static_cast<T>(v);
  return old;
}
inline unsigned atomicInc(unsigned* a, unsigned limit) {
  const unsigned old = *a; *a = old >= limit ? 0U : old + 1U; return old;
}
inline unsigned atomicDec(unsigned* a, unsigned limit) {
  const unsigned old = *a; *a = (old == 0U || old > limit) ? limit : old - 1U; return old;
}

// ---- math that CUDA has and C++ lacks ----------------------------------------------------------
inline double rsqrt(double x) { return 1.0 / std::sqrt(x); }
inline float rsqrtf(float x) { return 1.0f / std::sqrt(x); }
inline void sincos(double x, double* s, double* c) { *s = std::sin(x); *c = std::cos(x); }
inline void sincosf(float x, float* s, float* c) { *s = std::sin(x); *c = std::cos(x); }
inline double sinpi(double x) { return std::sin(M_PI * x); }
inline double cospi(double x) { return std::cos(M_PI * x); }
inline float sinpif(float x) { return std::sin(static_cast<float>(M_PI) * x); }
inline float cospif(float x) { return std::cos(static_cast<float>(M_PI) * x); }
inline double exp10(double x) { return std::pow(10.0, x); }
inline float exp10f(float x) { return std::pow(10.0f, x); }
inline double rhypot(double x, double y) { return 1.0 / std::hypot(x, y); }
inline double norm3d(double a, double b, double c) { return std::sqrt(a * a + b * b + c * c); }
inline float __fdividef(float a, float b) { return a / b; }
inline float __expf(float x) { return std::exp(x); }
inline float __logf(float x) { return std::log(x); }
inline float __sinf(float x) { return std::sin(x); }
inline float __cosf(float x) { return std::cos(x); }
inline float __powf(float a, float b) { return std::pow(a, b); }
inline float __saturatef(float x) { return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x); }
inline double __dsqrt_rn(double x) { return std::sqrt(x); }
inline int __float2int_rn(float x) { return static_cast<int>(std::nearbyint(x)); }
inline int __double2int_rn(double x) { return static_cast<int>(std::nearbyint(x)); }
// CUDA declares the classification functions in the global namespace.
using std::isfinite;
using std::isinf;
using std::isnan;
using std::signbit;
// CUDA's integer min/max overloads (device code calls min/max unqualified).
inline int min(int a, int b) { return a < b ? a : b; }
inline int max(int a, int b) { return a > b ? a : b; }
inline unsigned min(unsigned a, unsigned b) { return a < b ? a : b; }
inline unsigned max(unsigned a, unsigned b) { return a > b ? a : b; }
inline long long min(long long a, long long b) { return a < b ? a : b; }
inline long long max(long long a, long long b) { return a > b ? a : b; }
inline unsigned long long min(unsigned long long a, unsigned long long b) { return a < b ? a : b; }
inline unsigned long long max(unsigned long long a, unsigned long long b) { return a > b ? a : b; }
inline float min(float a, float b) { return std::fmin(a, b); }
inline float max(float a, float b) { return std::fmax(a, b); }
inline double min(double a, double b) { return std::fmin(a, b); }
inline double max(double a, double b) { return std::fmax(a, b); }

#endif  // GC2CL_REFERENCE_DEVICE_H
