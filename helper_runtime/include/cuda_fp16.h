// cuda_fp16.h (gc2cl host emulation): CUDA's __half as host code sees it — 16-bit IEEE binary16
// storage (the bytes that cross to the device), conversions rounding to nearest even as CUDA's
// __float2half_rn / __double2half do, and arithmetic computed in float and rounded back, which
// for + - * / is the correctly rounded binary16 result (float carries more than 2 x 11 + 2 bits).
// Host code of half-precision exports (rtwhalf.h, emxArray___half) compiles against it.
#ifndef GC2CL_CUDA_FP16_H
#define GC2CL_CUDA_FP16_H

#include <cmath>
#include <cstdint>
#include <cstring>

namespace gc2cl {
namespace fp16 {

// Rounds the binary value sign * 1.mant * 2^(exp) (mant: `mant_bits` fraction bits, implicit 1
// not included) to binary16 bits, to nearest even, with subnormals, overflow to infinity.
inline std::uint16_t round_to_half(std::uint32_t sign, int exp, std::uint64_t mant, int mant_bits) {
  const std::uint64_t full = mant | (std::uint64_t{1} << mant_bits);  // with the implicit 1
  int e = exp + 15;                                                   // biased half exponent
  int shift = mant_bits - 10;                                         // fraction bits to drop
  if (e <= 0) {
    shift += 1 - e;  // subnormal: the implicit 1 moves into the fraction
    e = 0;
  }
  if (e >= 0x1f) return static_cast<std::uint16_t>(sign | 0x7c00U);
  if (shift > 63) return static_cast<std::uint16_t>(sign);
  std::uint64_t kept = full >> shift;
  const std::uint64_t rest = full & ((std::uint64_t{1} << shift) - 1);
  const std::uint64_t halfway = std::uint64_t{1} << (shift - 1);
  if (rest > halfway || (rest == halfway && (kept & 1U) != 0)) ++kept;
  // A normal value keeps its implicit bit in `kept`; adding the exponent field with it carries
  // correctly into the next binade (or into infinity).
  const std::uint32_t bits = e == 0 ? static_cast<std::uint32_t>(kept)
                                    : (static_cast<std::uint32_t>(e - 1) << 10) + static_cast<std::uint32_t>(kept);
  return static_cast<std::uint16_t>(sign | (bits >= 0x7c00U ? 0x7c00U : bits));
}

inline std::uint16_t from_float(float f) {
  std::uint32_t x;
  std::memcpy(&x, &f, sizeof x);
  const std::uint32_t sign = (x >> 16) & 0x8000U;
  const int exp = static_cast<int>((x >> 23) & 0xffU);
  const std::uint32_t mant = x & 0x7fffffU;
  if (exp == 0xff) return static_cast<std::uint16_t>(sign | 0x7c00U | (mant != 0 ? 0x200U | (mant >> 13) : 0U));
  if (exp == 0) return static_cast<std::uint16_t>(sign);  // float subnormals are far below half's range
  return round_to_half(sign, exp - 127, mant, 23);
}

inline std::uint16_t from_double(double d) {
  std::uint64_t x;
  std::memcpy(&x, &d, sizeof x);
  const std::uint32_t sign = static_cast<std::uint32_t>((x >> 48) & 0x8000U);
  const int exp = static_cast<int>((x >> 52) & 0x7ffU);
  const std::uint64_t mant = x & 0xfffffffffffffULL;
  if (exp == 0x7ff) return static_cast<std::uint16_t>(sign | 0x7c00U | (mant != 0 ? 0x200U | static_cast<std::uint32_t>(mant >> 42) : 0U));
  if (exp == 0) return static_cast<std::uint16_t>(sign);
  return round_to_half(sign, exp - 1023, mant, 52);
}

inline float to_float(std::uint16_t h) {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000U) << 16;
  std::uint32_t exp = (h >> 10) & 0x1fU;
  std::uint32_t mant = h & 0x3ffU;
  std::uint32_t x;
  if (exp == 0x1f) {
    x = sign | 0x7f800000U | (mant << 13);
  } else if (exp != 0) {
    x = sign | ((exp + 112U) << 23) | (mant << 13);
  } else if (mant == 0) {
    x = sign;
  } else {  // subnormal: normalise
    exp = 113U;
    while ((mant & 0x400U) == 0) {
      mant <<= 1;
      --exp;
    }
    x = sign | (exp << 23) | ((mant & 0x3ffU) << 13);
  }
  float f;
  std::memcpy(&f, &x, sizeof f);
  return f;
}

}  // namespace fp16
}  // namespace gc2cl

struct __half {
  std::uint16_t __x;
  __half() = default;
  __half(float f) : __x(gc2cl::fp16::from_float(f)) {}
  __half(double d) : __x(gc2cl::fp16::from_double(d)) {}
  __half(int i) : __x(gc2cl::fp16::from_double(i)) {}
  __half(unsigned int i) : __x(gc2cl::fp16::from_double(i)) {}
  operator float() const { return gc2cl::fp16::to_float(__x); }
  __half& operator+=(__half o) { return *this = __half(float(*this) + float(o)); }
  __half& operator-=(__half o) { return *this = __half(float(*this) - float(o)); }
  __half& operator*=(__half o) { return *this = __half(float(*this) * float(o)); }
  __half& operator/=(__half o) { return *this = __half(float(*this) / float(o)); }
};
static_assert(sizeof(__half) == 2, "__half must be binary16 storage");

inline __half operator+(__half a, __half b) { return __half(float(a) + float(b)); }
inline __half operator-(__half a, __half b) { return __half(float(a) - float(b)); }
inline __half operator*(__half a, __half b) { return __half(float(a) * float(b)); }
inline __half operator/(__half a, __half b) { return __half(float(a) / float(b)); }
inline __half operator-(__half a) {
  __half r = a;
  r.__x = static_cast<std::uint16_t>(r.__x ^ 0x8000U);
  return r;
}
inline bool operator==(__half a, __half b) { return float(a) == float(b); }
inline bool operator!=(__half a, __half b) { return float(a) != float(b); }
inline bool operator<(__half a, __half b) { return float(a) < float(b); }
inline bool operator<=(__half a, __half b) { return float(a) <= float(b); }
inline bool operator>(__half a, __half b) { return float(a) > float(b); }
inline bool operator>=(__half a, __half b) { return float(a) >= float(b); }

struct __half2 {
  __half x, y;
};
typedef __half half;
typedef __half2 half2;

inline __half __float2half(float f) { return __half(f); }
inline __half __float2half_rn(float f) { return __half(f); }
inline __half __double2half(double d) { return __half(d); }
inline __half __int2half_rn(int i) { return __half(i); }
inline float __half2float(__half h) { return float(h); }
inline __half2 __floats2half2_rn(float a, float b) { return __half2{__half(a), __half(b)}; }
inline __half2 __float2half2_rn(float a) { return __half2{__half(a), __half(a)}; }
inline float __low2float(__half2 h) { return float(h.x); }
inline float __high2float(__half2 h) { return float(h.y); }
inline __half __ushort_as_half(unsigned short bits) {
  __half h;
  h.__x = bits;
  return h;
}
inline unsigned short __half_as_ushort(__half h) { return h.__x; }
inline __half __hadd(__half a, __half b) { return a + b; }
inline __half __hsub(__half a, __half b) { return a - b; }
inline __half __hmul(__half a, __half b) { return a * b; }
inline __half __hdiv(__half a, __half b) { return a / b; }
inline __half __hneg(__half a) { return -a; }
inline __half __habs(__half a) {
  a.__x = static_cast<std::uint16_t>(a.__x & 0x7fffU);
  return a;
}
inline __half __hfma(__half a, __half b, __half c) {  // one rounding, as CUDA's fused form
  return __half(std::fma(double(float(a)), double(float(b)), double(float(c))));
}
inline bool __heq(__half a, __half b) { return a == b; }
inline bool __hne(__half a, __half b) { return a != b; }
inline bool __hlt(__half a, __half b) { return a < b; }
inline bool __hle(__half a, __half b) { return a <= b; }
inline bool __hgt(__half a, __half b) { return a > b; }
inline bool __hge(__half a, __half b) { return a >= b; }
inline bool __hisnan(__half a) { return (a.__x & 0x7fffU) > 0x7c00U; }
inline bool __hisinf(__half a) { return (a.__x & 0x7fffU) == 0x7c00U; }
inline __half hsqrt(__half a) { return __half(std::sqrt(float(a))); }
inline __half hexp(__half a) { return __half(std::exp(float(a))); }
inline __half hlog(__half a) { return __half(std::log(float(a))); }
inline __half hlog10(__half a) { return __half(std::log10(float(a))); }
inline __half hsin(__half a) { return __half(std::sin(float(a))); }
inline __half hcos(__half a) { return __half(std::cos(float(a))); }
inline __half hfloor(__half a) { return __half(std::floor(float(a))); }
inline __half hceil(__half a) { return __half(std::ceil(float(a))); }
inline __half htrunc(__half a) { return __half(std::trunc(float(a))); }
inline __half hrint(__half a) { return __half(std::nearbyint(float(a))); }

#endif  // GC2CL_CUDA_FP16_H
