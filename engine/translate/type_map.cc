#include "translate/type_map.h"

#include <map>

namespace gc2cl {
namespace {

ScalarType make(ScalarClass cls, int bytes, bool is_signed, const char* cl, const char* cpp) {
  ScalarType t;
  t.cls = cls;
  t.bytes = bytes;
  t.is_signed = is_signed;
  t.cl_type = cl;
  t.cpp_type = cpp;
  return t;
}

const std::map<std::string, ScalarType>& table() {
  static const std::map<std::string, ScalarType> k_table = [] {
    std::map<std::string, ScalarType> m;
    const ScalarType b = make(ScalarClass::Bool, 1, false, "uchar", "uint8_t");
    const ScalarType i8 = make(ScalarClass::Integer, 1, true, "char", "int8_t");
    const ScalarType u8 = make(ScalarClass::Integer, 1, false, "uchar", "uint8_t");
    const ScalarType i16 = make(ScalarClass::Integer, 2, true, "short", "int16_t");
    const ScalarType u16 = make(ScalarClass::Integer, 2, false, "ushort", "uint16_t");
    const ScalarType i32 = make(ScalarClass::Integer, 4, true, "int", "int32_t");
    const ScalarType u32 = make(ScalarClass::Integer, 4, false, "uint", "uint32_t");
    const ScalarType i64 = make(ScalarClass::Integer, 8, true, "long", "int64_t");
    const ScalarType u64 = make(ScalarClass::Integer, 8, false, "ulong", "uint64_t");
    const ScalarType f32 = make(ScalarClass::Float, 4, true, "float", "float");
    const ScalarType f64 = make(ScalarClass::Float, 8, true, "double", "double");
    const ScalarType f16 = make(ScalarClass::Half, 2, true, "half", "uint16_t");
    for (const char* n : {"bool", "boolean_T", "boolean"}) m[n] = b;
    for (const char* n : {"char", "signed char", "char_T", "int8_T", "int8_t"}) m[n] = i8;
    for (const char* n : {"unsigned char", "uchar_T", "uint8_T", "uint8_t", "uchar", "byte_T"}) m[n] = u8;
    for (const char* n : {"short", "short int", "signed short", "signed short int", "int16_T",
                          "int16_t"}) m[n] = i16;
    for (const char* n : {"unsigned short", "unsigned short int", "uint16_T", "uint16_t", "ushort"})
      m[n] = u16;
    for (const char* n : {"int", "signed", "signed int", "int32_T", "int32_t", "int_T"}) m[n] = i32;
    for (const char* n : {"unsigned", "unsigned int", "uint32_T", "uint32_t", "uint_T", "uint"})
      m[n] = u32;
    for (const char* n : {"long", "long int", "signed long", "long long", "long long int",
                          "signed long long", "signed long long int", "int64_T", "int64_t",
                          "ptrdiff_t", "intptr_t"}) m[n] = i64;
    for (const char* n : {"unsigned long", "unsigned long int", "unsigned long long",
                          "unsigned long long int", "uint64_T", "uint64_t", "size_t", "uintptr_t",
                          "ulong"}) m[n] = u64;
    for (const char* n : {"float", "real32_T"}) m[n] = f32;
    for (const char* n : {"double", "real_T", "real64_T"}) m[n] = f64;
    for (const char* n : {"__half", "half", "real16_T"}) m[n] = f16;
    return m;
  }();
  return k_table;
}

bool is_size_like(const std::string& type) {
  return type == "size_t" || type == "ptrdiff_t" || type == "intptr_t" || type == "uintptr_t";
}

bool is_long_spelling(const std::string& type) {
  // Spellings whose width differs between hosts (long) or that OpenCL C does not have (long long).
  return type.find("long") != std::string::npos;
}

}  // namespace

ScalarType classify_scalar(const std::string& type) {
  auto it = table().find(type);
  if (it == table().end()) return ScalarType{};
  return it->second;
}

std::string host_scalar_arg_type(const std::string& type, const ScalarType& scalar) {
  if (scalar.cls == ScalarClass::Bool) return "unsigned char";
  if (is_size_like(type) || is_long_spelling(type)) return "std::" + scalar.cpp_type;
  return type;
}

std::string cl_boundary_type(const std::string& type) {
  const ScalarType scalar = classify_scalar(type);
  if (scalar.cls == ScalarClass::Bool) return "uchar";
  // Storage only (vload_half / vstore_half); spelled through a macro of gc2cl_device.h, as `half`
  // itself is renamed where GPU Coder uses it as a variable name.
  if (scalar.cls == ScalarClass::Half) return "gc2cl_half";
  if (scalar.cls == ScalarClass::Integer && (is_size_like(type) || is_long_spelling(type)))
    return scalar.cl_type;
  if (type == "signed char") return "char";
  return type;
}

}  // namespace gc2cl
