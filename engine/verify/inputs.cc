#include "verify/inputs.h"

#include <cmath>
#include <cstring>
#include <limits>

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

void append_value(std::string* out, ElemType t, Rng& r, int kind) {
  switch (t) {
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

}  // namespace

const char* run_kind(int run) {
  static const char* kinds[] = {"uniform", "zeros", "edge", "signed"};
  return kinds[run % 4];
}

std::string make_inputs(const EntryPoint& entry, std::uint64_t seed, int run) {
  Rng r{seed * 1000003ULL + static_cast<std::uint64_t>(run)};
  std::string out;
  for (const EntryParam& p : entry.params) {
    if (p.role == EntryParam::Role::DataOut || p.role == EntryParam::Role::SizeOut ||
        p.role == EntryParam::Role::Workspace) {
      continue;
    }
    for (std::uint64_t i = 0; i < p.count; ++i) {
      if (p.fields.empty()) append_value(&out, p.elem, r, run % 4);
      for (const auto& f : p.fields) append_value(&out, f.second, r, run % 4);
    }
  }
  return out;
}

std::uint64_t input_bytes(const EntryPoint& entry) {
  std::uint64_t bytes = 0;
  for (const EntryParam& p : entry.params) {
    if (p.role == EntryParam::Role::DataOut || p.role == EntryParam::Role::SizeOut ||
        p.role == EntryParam::Role::Workspace) {
      continue;
    }
    std::uint64_t record = p.fields.empty() ? elem_info(p.elem).bytes : 0;
    for (const auto& f : p.fields) record += elem_info(f.second).bytes;
    bytes += p.count * record;
  }
  return bytes;
}

}  // namespace gc2cl
