#include "verify/compare.h"

#include <cmath>
#include <cstring>
#include <sstream>

namespace gc2cl {

namespace {

template <class T>
T load(const std::string& bytes, std::uint64_t i) {
  T v;
  std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
  return v;
}

// Maps the bit pattern to an integer that orders like the value (-0 and +0 both to 0).
template <class Bits, class F>
std::int64_t ordered(F v) {
  Bits b;
  std::memcpy(&b, &v, sizeof b);
  const Bits sign = Bits{1} << (sizeof(Bits) * 8 - 1);
  return (b & sign) ? -static_cast<std::int64_t>(b & ~sign) : static_cast<std::int64_t>(b);
}

// Element i of the reference is defined when both poisonings gave the same bytes.
bool defined(const std::string* alt, const std::string& ref, std::uint64_t i, std::size_t size) {
  return alt == nullptr || alt->compare(i * size, size, ref, i * size, size) == 0;
}

// One element of a floating-point output, read from both runs: the two values as doubles (exact
// for every stored type) and their distance in ULPs of the stored type.
struct FloatElement {
  double a, b;
  std::uint64_t ulps;
  bool is_nan_a, is_nan_b;
};

// float and double.
template <class F>
struct IeeeReader {
  static constexpr std::size_t size = sizeof(F);
  static constexpr int digits = sizeof(F) == 8 ? 17 : 9;
  static FloatElement read(const std::string& ref, const std::string& got, std::uint64_t i);
};

template <class F>
FloatElement IeeeReader<F>::read(const std::string& ref, const std::string& got, std::uint64_t i) {
  const F a = load<F>(ref, i), b = load<F>(got, i);
  const bool nan = std::isnan(a) || std::isnan(b);
  return {a, b, nan ? 0 : ulp_distance(a, b), std::isnan(a), std::isnan(b)};
}

// The value of IEEE binary16 bits (exact in float).
float half_value(std::uint16_t h) {
  const int exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
  float v;
  if (exponent == 0) v = std::ldexp(static_cast<float>(mantissa), -24);
  else if (exponent == 31) v = mantissa != 0 ? NAN : INFINITY;
  else v = std::ldexp(static_cast<float>(mantissa | 0x400), exponent - 25);
  return (h & 0x8000U) ? -v : v;
}

// Half precision (real16_T, __half): NaN equals NaN whatever its payload, and ULPs are half's,
// counted on the ordered bit patterns.
struct HalfReader {
  static constexpr std::size_t size = 2;
  static constexpr int digits = 9;
  static FloatElement read(const std::string& ref, const std::string& got, std::uint64_t i) {
    const std::uint16_t x = load<std::uint16_t>(ref, i), y = load<std::uint16_t>(got, i);
    const std::int64_t ox = (x & 0x8000U) ? -static_cast<std::int64_t>(x & 0x7fffU) : x;
    const std::int64_t oy = (y & 0x8000U) ? -static_cast<std::int64_t>(y & 0x7fffU) : y;
    const float a = half_value(x), b = half_value(y);
    return {a, b, static_cast<std::uint64_t>(ox > oy ? ox - oy : oy - ox), std::isnan(a), std::isnan(b)};
  }
};

std::string show(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

// The reference's rounding error at element i: how far its directed-rounding runs moved it (0
// where one is NaN or infinite and the other not, or none is given).
template <class Reader>
double rounding_error(const std::string& ref, const std::vector<const std::string*>& rounded, std::uint64_t i) {
  double err = 0.0;
  for (const std::string* r : rounded) {
    const FloatElement e = Reader::read(ref, *r, i);
    if (e.is_nan_a || e.is_nan_b || std::isinf(e.a) || std::isinf(e.b)) continue;
    err = std::fmax(err, std::fabs(e.a - e.b));
  }
  return err;
}

// The root mean square of rounding_error over the output's finite elements: transforms and
// reductions (an FFT, a matrix product) spread rounding error over a whole output, so an element's
// own change under directed rounding can be near zero by chance while its error is not.
template <class Reader>
double rms_rounding_error(const std::string& ref, const std::vector<const std::string*>& rounded, std::uint64_t n) {
  if (rounded.empty()) return 0.0;
  double sum = 0.0;
  std::uint64_t count = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const double e = rounding_error<Reader>(ref, rounded, i);
    if (!std::isfinite(e)) continue;
    sum += e * e;
    ++count;
  }
  return count == 0 ? 0.0 : std::sqrt(sum / static_cast<double>(count));
}

template <class Reader>
void compare_floats(const std::string& ref, const std::string& got, std::uint64_t n,
                    const Tolerance& tol, const std::string* alt,
                    const std::vector<const std::string*>& rounded, OutputComparison* c) {
  const bool accuracy = tol.rtol <= 0.0 && tol.accuracy > 0.0 && !rounded.empty();
  const double output_error = accuracy ? rms_rounding_error<Reader>(ref, rounded, n) : 0.0;
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!defined(alt, ref, i, Reader::size)) {
      ++c->undefined;
      continue;
    }
    const FloatElement e = Reader::read(ref, got, i);
    bool equal;
    if (e.is_nan_a || e.is_nan_b) {
      equal = e.is_nan_a && e.is_nan_b;
    } else {
      const double abs = std::isinf(e.a) || std::isinf(e.b) ? (e.a == e.b ? 0.0 : INFINITY) : std::fabs(e.a - e.b);
      if (e.ulps > c->max_ulp_error) c->max_ulp_error = e.ulps;
      if (abs > c->max_abs_error) c->max_abs_error = abs;
      equal = tol.rtol > 0.0 ? (e.a == e.b || abs <= tol.rtol * std::fmax(1.0, std::fmax(std::fabs(e.a), std::fabs(e.b))))
                             : e.ulps <= tol.ulp;
      if (accuracy) {
        const double own = std::fmax(rounding_error<Reader>(ref, rounded, i), output_error);
        c->max_reference_error = std::fmax(c->max_reference_error, own);
        if (!equal && std::isfinite(abs) && abs <= tol.accuracy * own) {
          equal = true;
          ++c->within_accuracy;
        }
      }
    }
    if (!equal) {
      ++c->mismatches;
      if (c->first_index < 0) {
        c->first_index = static_cast<std::int64_t>(i);
        c->reference_value = show(e.a, Reader::digits);
        c->translated_value = show(e.b, Reader::digits);
      }
    }
  }
}

template <class I>
void compare_ints(const std::string& ref, const std::string& got, std::uint64_t n,
                  const std::string* alt, OutputComparison* c) {
  for (std::uint64_t i = 0; i < n; ++i) {
    if (!defined(alt, ref, i, sizeof(I))) {
      ++c->undefined;
      continue;
    }
    const I a = load<I>(ref, i), b = load<I>(got, i);
    if (a == b) continue;
    ++c->mismatches;
    if (c->first_index < 0) {
      c->first_index = static_cast<std::int64_t>(i);
      c->reference_value = std::to_string(static_cast<long long>(a));
      c->translated_value = std::to_string(static_cast<long long>(b));
      if (!std::is_signed<I>::value) {
        c->reference_value = std::to_string(static_cast<unsigned long long>(a));
        c->translated_value = std::to_string(static_cast<unsigned long long>(b));
      }
    }
  }
}

}  // namespace

std::uint64_t ulp_distance(double a, double b) {
  const std::int64_t x = ordered<std::uint64_t>(a), y = ordered<std::uint64_t>(b);
  return x > y ? static_cast<std::uint64_t>(x) - static_cast<std::uint64_t>(y)
               : static_cast<std::uint64_t>(y) - static_cast<std::uint64_t>(x);
}
std::uint64_t ulp_distance(float a, float b) {
  const std::int64_t x = ordered<std::uint32_t>(a), y = ordered<std::uint32_t>(b);
  return static_cast<std::uint64_t>(x > y ? x - y : y - x);
}

bool read_outputs(const std::string& bytes, const std::vector<ElemType>& types,
                  std::vector<std::pair<std::uint64_t, std::string>>* out) {
  std::size_t pos = 0;
  for (ElemType t : types) {
    std::uint64_t n = 0;
    if (bytes.size() - pos < sizeof n) return false;
    std::memcpy(&n, bytes.data() + pos, sizeof n);
    pos += sizeof n;
    const std::size_t size = elem_info(t).bytes;
    if (n > (bytes.size() - pos) / size) return false;
    out->push_back({n, bytes.substr(pos, n * size)});
    pos += n * size;
  }
  return pos == bytes.size();
}

OutputComparison compare_output(const std::string& name, ElemType elem, std::uint64_t ref_count,
                                const std::string& ref, std::uint64_t got_count,
                                const std::string& got, const Tolerance& tolerance,
                                const std::string* ref_alt, const std::vector<const std::string*>& rounded_in) {
  OutputComparison c;
  c.name = name;
  c.elem = elem;
  c.reference_count = ref_count;
  c.translated_count = got_count;
  const std::uint64_t n = ref_count < got_count ? ref_count : got_count;
  const std::string* alt = ref_alt != nullptr && ref_alt->size() == ref.size() ? ref_alt : nullptr;
  std::vector<const std::string*> rounded;
  for (const std::string* r : rounded_in) {
    if (r != nullptr && r->size() == ref.size()) rounded.push_back(r);
  }
  switch (elem) {
    case ElemType::F64: compare_floats<IeeeReader<double>>(ref, got, n, tolerance, alt, rounded, &c); break;
    case ElemType::F32: compare_floats<IeeeReader<float>>(ref, got, n, tolerance, alt, rounded, &c); break;
    case ElemType::F16: compare_floats<HalfReader>(ref, got, n, tolerance, alt, rounded, &c); break;
    case ElemType::I8: compare_ints<std::int8_t>(ref, got, n, alt, &c); break;
    case ElemType::U8: compare_ints<std::uint8_t>(ref, got, n, alt, &c); break;
    case ElemType::Bool: compare_ints<std::uint8_t>(ref, got, n, alt, &c); break;
    case ElemType::I16: compare_ints<std::int16_t>(ref, got, n, alt, &c); break;
    case ElemType::U16: compare_ints<std::uint16_t>(ref, got, n, alt, &c); break;
    case ElemType::I32: compare_ints<std::int32_t>(ref, got, n, alt, &c); break;
    case ElemType::U32: compare_ints<std::uint32_t>(ref, got, n, alt, &c); break;
    case ElemType::I64: compare_ints<std::int64_t>(ref, got, n, alt, &c); break;
    case ElemType::U64: compare_ints<std::uint64_t>(ref, got, n, alt, &c); break;
  }
  if (ref_count != got_count) {
    c.mismatches += (ref_count > got_count ? ref_count - got_count : got_count - ref_count);
    if (c.first_index < 0) {
      c.first_index = static_cast<std::int64_t>(n);
      c.reference_value = ref_count > n ? "(element)" : "(none: " + std::to_string(ref_count) + " elements)";
      c.translated_value = got_count > n ? "(element)" : "(none: " + std::to_string(got_count) + " elements)";
    }
  }
  c.pass = c.mismatches == 0;
  return c;
}

}  // namespace gc2cl
