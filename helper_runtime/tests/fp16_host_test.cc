// cuda_fp16.h on the host: every binary16 value round-trips through float and double, values
// halfway between two neighbours round to the even one, overflow gives infinity, and arithmetic
// is the correctly rounded result.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "cuda_fp16.h"

TEST_CASE("every binary16 value round-trips through float and double", "[fp16]") {
  int bad = 0;
  for (std::uint32_t bits = 0; bits <= 0xffffU; ++bits) {
    const __half h = __ushort_as_half(static_cast<unsigned short>(bits));
    const float f = __half2float(h);
    if (__hisnan(h)) {
      bad += !std::isnan(f) || !__hisnan(__float2half(f)) || !__hisnan(__double2half(f));
      continue;
    }
    bad += __half_as_ushort(__float2half(f)) != bits;
    bad += __half_as_ushort(__double2half(static_cast<double>(f))) != bits;
  }
  CHECK(bad == 0);
}

TEST_CASE("halfway values round to even; overflow and underflow", "[fp16]") {
  int bad = 0;
  for (std::uint32_t bits = 0; bits < 0x7bffU; ++bits) {  // positive finite neighbours
    const double lo = __half2float(__ushort_as_half(static_cast<unsigned short>(bits)));
    const double hi = __half2float(__ushort_as_half(static_cast<unsigned short>(bits + 1)));
    const double mid = (lo + hi) / 2;  // exact in double
    const unsigned short even = static_cast<unsigned short>((bits & 1U) == 0 ? bits : bits + 1);
    bad += __half_as_ushort(__double2half(mid)) != even;
    bad += __half_as_ushort(__float2half(static_cast<float>(mid))) != even;  // exact in float too
    bad += __half_as_ushort(__double2half(std::nextafter(mid, hi))) != bits + 1;
    bad += __half_as_ushort(__double2half(std::nextafter(mid, lo))) != bits;
  }
  CHECK(bad == 0);
  CHECK(__hisinf(__float2half(65520.0F)));          // halfway to the next binade: rounds up
  CHECK(__half2float(__float2half(65519.0F)) == 65504.0F);
  CHECK(__half_as_ushort(__float2half(-1e-9F)) == 0x8000U);  // -0
  CHECK(__half_as_ushort(__double2half(5.960464477539063e-08)) == 0x0001U);  // 2^-24
  CHECK(__half_as_ushort(__double2half(2.9802322387695312e-08)) == 0x0000U);  // 2^-25: ties to 0
  CHECK(__hisnan(__float2half(std::numeric_limits<float>::quiet_NaN())));
}

TEST_CASE("half arithmetic is the correctly rounded result", "[fp16]") {
  const __half a = __float2half(1.0F), b = __float2half(0.0009765625F);  // 2^-10: one ulp of 1
  CHECK(__half2float(a + b) == 1.0009765625F);
  CHECK(__half2float(__hmul(__float2half(3.0F), __float2half(0.1F))) ==
        __half2float(__float2half(3.0F * __half2float(__float2half(0.1F)))));
  CHECK(__half2float(-a) == -1.0F);
  CHECK(__hlt(b, a));
  CHECK(__half2float(hsqrt(__float2half(4.0F))) == 2.0F);
}
