#include "verify/inputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

namespace gc2cl {

namespace {

// splitmix64: a fixed generator, so inputs do not depend on the standard library's distributions.
struct Rng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

template <class T>
void append(std::string* out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out->append(b, sizeof(T));
}

double float_value(Rng& r, int kind) {
  if (kind == 1) return 0.0;
  if (kind == 2) {
    static const double edge[] = {0.0, -0.0, 1.0, -1.0, 0.5, -2.0, 1e-300, -1e300,
                                  std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(), 3.0};
    return edge[r.next() % (sizeof edge / sizeof edge[0])];
  }
  return kind == 0 ? 10.0 * r.unit() : -10.0 + 20.0 * r.unit();
}

std::int64_t int_value(Rng& r, int kind, bool is_signed) {
  if (kind == 1) return 0;
  if (kind == 2) {
    static const std::int64_t edge[] = {0, 1, -1, 2, -2, 7, 31, 100};
    const std::int64_t v = edge[r.next() % (sizeof edge / sizeof edge[0])];
    return is_signed ? v : (v < 0 ? -v : v);
  }
  if (kind == 0 || !is_signed) return static_cast<std::int64_t>(r.next() % 101U);
  return static_cast<std::int64_t>(r.next() % 201U) - 100;
}

// IEEE binary16 bits of a float, rounded to nearest even (NaN stays NaN, overflow is Inf).
std::uint16_t half_bits(float f) {
  std::uint32_t x;
  std::memcpy(&x, &f, sizeof x);
  const std::uint16_t sign = static_cast<std::uint16_t>((x >> 16) & 0x8000U);
  const std::uint32_t abs = x & 0x7fffffffU;
  if (abs > 0x7f800000U) return static_cast<std::uint16_t>(sign | 0x7e00U);
  if (abs >= 0x477ff000U) return static_cast<std::uint16_t>(sign | 0x7c00U);  // rounds past 65504
  if (abs < 0x38800000U) {  // subnormal half (or zero): scale to units of 2^-24
    const float scaled = std::fabs(f) * 0x1.0p24f;
    return static_cast<std::uint16_t>(sign | static_cast<std::uint16_t>(std::nearbyint(scaled)));
  }
  const std::uint32_t mantissa = abs & 0x7fffffU;
  std::uint32_t h = ((abs >> 23) - 112U) << 10 | (mantissa >> 13);
  const std::uint32_t rest = mantissa & 0x1fffU;
  if (rest > 0x1000U || (rest == 0x1000U && (h & 1U))) ++h;
  return static_cast<std::uint16_t>(sign | h);
}

void append_value(std::string* out, ElemType t, Rng& r, int kind) {
  switch (t) {
    case ElemType::F16: append(out, half_bits(static_cast<float>(float_value(r, kind)))); break;
    case ElemType::F64: append(out, float_value(r, kind)); break;
    case ElemType::F32: append(out, static_cast<float>(float_value(r, kind))); break;
    case ElemType::Bool: append(out, static_cast<std::uint8_t>(kind == 1 ? 0 : r.next() & 1U)); break;
    case ElemType::I8: append(out, static_cast<std::int8_t>(int_value(r, kind, true))); break;
    case ElemType::U8: append(out, static_cast<std::uint8_t>(int_value(r, kind, false))); break;
    case ElemType::I16: append(out, static_cast<std::int16_t>(int_value(r, kind, true))); break;
    case ElemType::U16: append(out, static_cast<std::uint16_t>(int_value(r, kind, false))); break;
    case ElemType::I32: append(out, static_cast<std::int32_t>(int_value(r, kind, true))); break;
    case ElemType::U32: append(out, static_cast<std::uint32_t>(int_value(r, kind, false))); break;
    case ElemType::I64: append(out, static_cast<std::int64_t>(int_value(r, kind, true))); break;
    case ElemType::U64: append(out, static_cast<std::uint64_t>(int_value(r, kind, false))); break;
  }
}

using Role = EntryParam::Role;

bool takes_no_bytes(Role role) {
  return role == Role::DataOut || role == Role::SizeOut || role == Role::Workspace ||
         role == Role::SizeIn || role == Role::EmxOut;
}

bool sized(Role role) { return role == Role::VarIn || role == Role::EmxIn || role == Role::EmxInOut; }

int value_lanes(const EntryParam& p) {
  const std::string& t = p.data_type.empty() ? p.c_type : p.data_type;
  return t.rfind("creal", 0) == 0 ? 2 : 1;
}

// The run's length of every variable dimension: 0 in the zeros run, 1 in the edge run, odd in the
// signed run, 2..40 in the uniform run. One length for all inputs of a run, so inputs an
// entry point combines element-wise (or as square matrices) agree in size.
std::int32_t run_length(Rng& r, int kind) {
  if (kind == 1) return 0;
  if (kind == 2) return 1;
  if (kind == 3) return static_cast<std::int32_t>(1 + 2 * (r.next() % 20U));
  return static_cast<std::int32_t>(2 + r.next() % 39U);
}

// The sizes of a sized input in this run; a *_data input's fit its capacity.
std::vector<std::int32_t> sizes_of(const EntryParam& p, std::int32_t length) {
  const std::uint64_t capacity = p.role == Role::VarIn ? p.count / static_cast<std::uint64_t>(value_lanes(p)) : ~0ULL;
  for (std::int32_t n = length;; --n) {
    std::vector<std::int32_t> sizes;
    std::uint64_t elements = 1;
    for (int d : p.dims) {
      sizes.push_back(d < 0 ? n : d);
      elements *= static_cast<std::uint64_t>(sizes.back());
    }
    if (elements <= capacity || n <= 0) return sizes;
  }
}

std::uint64_t elements_of(const std::vector<std::int32_t>& sizes) {
  std::uint64_t n = 1;
  for (std::int32_t s : sizes) n *= s < 0 ? 0 : static_cast<std::uint64_t>(s);
  return n;
}

std::uint64_t record_bytes(const EntryParam& p) {
  std::uint64_t record = p.fields.empty() ? elem_info(p.elem).bytes : 0;
  for (const auto& f : p.fields) record += elem_info(f.elem).bytes * f.count;
  return record;
}

// The coverage search's structured families (search_family): each element's value from its
// index i in its parameter, n the parameter's element count, and the attempt's scale.
enum class Family { Defaults, Scaled, Ramp, Reversed, Checkerboard, Dominant, Count };
const char* family_name(Family f) {
  static const char* names[] = {"argument defaults", "scaled", "ramp", "reversed", "checkerboard",
                                "diagonally-dominant"};
  return names[static_cast<int>(f)];
}

double family_value(Family f, Rng& r, std::uint64_t i, std::uint64_t n, double scale) {
  switch (f) {
    case Family::Defaults:  // parameters without defaults: uniform at the drawn scale
    case Family::Scaled: return scale * r.unit();
    case Family::Ramp: return static_cast<double>(i) * scale / static_cast<double>(n > 1 ? n - 1 : 1);
    case Family::Reversed: return static_cast<double>(n - 1 - i) * scale / static_cast<double>(n > 1 ? n - 1 : 1);
    case Family::Checkerboard: {
      // A square grid when n is one (an image), else alternating elements.
      const std::uint64_t side = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(n)));
      const std::uint64_t cell = side * side == n && side > 1 ? (i / side + i % side) : i;
      return (cell % 2) * scale;
    }
    case Family::Dominant: {
      // A square matrix when n is one: identity times n plus small noise (SPD-like, well conditioned).
      const std::uint64_t side = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(n)));
      const bool diagonal = side * side == n && i / side == i % side;
      return (diagonal ? static_cast<double>(side + 1) : 0.0) + 0.1 * r.unit();
    }
    case Family::Count: break;
  }
  return 0.0;
}

void append_family_value(std::string* out, ElemType t, double v) {
  const double clipped = std::max(-1e18, std::min(1e18, v));
  switch (t) {
    case ElemType::F16: append(out, half_bits(static_cast<float>(v))); break;
    case ElemType::F64: append(out, v); break;
    case ElemType::F32: append(out, static_cast<float>(v)); break;
    case ElemType::Bool: append(out, static_cast<std::uint8_t>(v != 0.0)); break;
    case ElemType::I8: append(out, static_cast<std::int8_t>(std::max(-128.0, std::min(127.0, v)))); break;
    case ElemType::U8: append(out, static_cast<std::uint8_t>(std::max(0.0, std::min(255.0, v)))); break;
    case ElemType::I16: append(out, static_cast<std::int16_t>(std::max(-32768.0, std::min(32767.0, v)))); break;
    case ElemType::U16: append(out, static_cast<std::uint16_t>(std::max(0.0, std::min(65535.0, v)))); break;
    case ElemType::I32: append(out, static_cast<std::int32_t>(std::max(-2e9, std::min(2e9, v)))); break;
    case ElemType::U32: append(out, static_cast<std::uint32_t>(std::max(0.0, std::min(4e9, v)))); break;
    case ElemType::I64: append(out, static_cast<std::int64_t>(clipped)); break;
    case ElemType::U64: append(out, static_cast<std::uint64_t>(std::max(0.0, clipped))); break;
  }
}

// A sized input's int32 sizes for this run's length, appended; the element count to follow (a
// fixed-size parameter's own count, appending nothing).
std::uint64_t append_sizes(const EntryParam& p, std::int32_t length, std::string* out) {
  if (!sized(p.role)) return p.count;
  const std::vector<std::int32_t> sizes = sizes_of(p, length);
  for (std::int32_t s : sizes) append(out, s);
  return elements_of(sizes) * static_cast<std::uint64_t>(value_lanes(p));
}

}  // namespace

std::string make_search_inputs(const EntryPoint& entry, std::uint64_t seed, int attempt, std::string* kind) {
  Rng r{seed * 7919ULL + 0x5ea4c4ULL + static_cast<std::uint64_t>(attempt) * 1000003ULL};
  // The `arguments` defaults (where the source has them) lead every round of families.
  const bool has_defaults = std::any_of(entry.params.begin(), entry.params.end(),
                                        [](const EntryParam& p) { return !p.defaults.empty(); });
  const int first = has_defaults ? 0 : 1, families = static_cast<int>(Family::Count) - first;
  const Family family = static_cast<Family>(first + attempt % families);
  // Magnitudes from 10^-2 to 10^5, so domain checks (a sampling rate above a frequency limit, a
  // count above a threshold) are met by some attempt; lengths from 1 to 256.
  const double scale = std::pow(10.0, static_cast<double>(static_cast<int>(r.next() % 8U)) - 2.0);
  const std::int32_t length = static_cast<std::int32_t>(1 + r.next() % 256U);
  std::string out;
  for (const EntryParam& p : entry.params) {
    if (takes_no_bytes(p.role)) continue;
    const std::uint64_t count = append_sizes(p, length, &out);
    if (family == Family::Defaults && !p.defaults.empty() && p.fields.empty()) {
      for (std::uint64_t i = 0; i < count; ++i) append_family_value(&out, p.elem, p.defaults[i % p.defaults.size()]);
      continue;
    }
    // Each leaf of a struct, or the parameter itself, as one array of `count` records' values.
    const std::uint64_t leaves = p.fields.empty() ? 1 : p.fields.size();
    for (std::uint64_t i = 0; i < count; ++i) {
      for (std::uint64_t l = 0; l < leaves; ++l) {
        const ElemType t = p.fields.empty() ? p.elem : p.fields[l].elem;
        const std::uint64_t per = p.fields.empty() ? 1 : p.fields[l].count;
        for (std::uint64_t c = 0; c < per; ++c) {
          append_family_value(&out, t, family_value(family, r, i * per + c, count * per, scale));
        }
      }
    }
  }
  char label[96];
  std::snprintf(label, sizeof label, "search: %s, scale %g, length %d", family_name(family), scale,
                static_cast<int>(length));
  *kind = label;
  return out;
}

const char* run_kind(int run) {
  static const char* kinds[] = {"uniform", "zeros", "edge", "signed"};
  return kinds[run % 4];
}

std::string make_inputs(const EntryPoint& entry, std::uint64_t seed, int run) {
  Rng r{seed * 1000003ULL + static_cast<std::uint64_t>(run)};
  const int kind = run % 4;
  const bool any_sized = std::any_of(entry.params.begin(), entry.params.end(),
                                     [](const EntryParam& p) { return sized(p.role); });
  // Drawn only where used, so the inputs of fixed-size entry points stay what they were.
  const std::int32_t length = any_sized ? run_length(r, kind) : 0;
  std::string out;
  for (const EntryParam& p : entry.params) {
    if (takes_no_bytes(p.role)) continue;
    const std::uint64_t count = append_sizes(p, length, &out);
    for (std::uint64_t i = 0; i < count; ++i) {
      if (p.fields.empty()) append_value(&out, p.elem, r, kind);
      for (const auto& f : p.fields) {
        for (std::uint64_t c = 0; c < f.count; ++c) append_value(&out, f.elem, r, kind);
      }
    }
  }
  return out;
}

std::uint64_t input_bytes(const EntryPoint& entry, const std::string& file) {
  std::uint64_t bytes = 0;
  for (const EntryParam& p : entry.params) {
    if (takes_no_bytes(p.role)) continue;
    if (!sized(p.role)) {
      bytes += p.count * record_bytes(p);
      continue;
    }
    std::vector<std::int32_t> sizes(p.dims.size());
    const std::uint64_t header = sizes.size() * sizeof(std::int32_t);
    if (file.size() < bytes + header) return bytes + header;  // too short to hold the sizes
    std::memcpy(sizes.data(), file.data() + bytes, header);
    bytes += header + elements_of(sizes) * static_cast<std::uint64_t>(value_lanes(p)) * record_bytes(p);
  }
  return bytes;
}

}  // namespace gc2cl
