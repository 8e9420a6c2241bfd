// What the translator knows about the scalar types that cross the kernel boundary: their OpenCL C
// spelling, their fixed-width C++ spelling, size and alignment (for argument packing) and whether
// they need an optional OpenCL feature (fp64, 64-bit integers, fp16).
#pragma once
#include <string>

namespace gc2cl {

enum class ScalarClass { NotScalar, Bool, Integer, Float, Half };

struct ScalarType {
  ScalarClass cls = ScalarClass::NotScalar;
  int bytes = 0;            // size == alignment for every scalar here
  bool is_signed = false;
  std::string cl_type;      // OpenCL C spelling at the kernel boundary: "uchar", "int", "ulong", "double"
  std::string cpp_type;     // fixed-width C++ spelling for packed structs: "uint8_t", "int32_t", ...
  bool needs_fp64() const { return cls == ScalarClass::Float && bytes == 8; }
  bool needs_int64() const { return cls == ScalarClass::Integer && bytes == 8; }
};

// Classifies a whitespace-normalised base type as the structure scan gives it ("real_T",
// "unsigned int", "long long", "boolean_T", "size_t"). Types it does not know (structs, typedefs of
// the export, emxArray_*) come back as NotScalar.
ScalarType classify_scalar(const std::string& type);

// The C++ spelling the host uses for scalar_arg<T>: the CUDA type itself, except bool-like types
// (unsigned char at the boundary) and size_t-like types (fixed to 64 bits).
std::string host_scalar_arg_type(const std::string& type, const ScalarType& scalar);

// The OpenCL C spelling of a pointee / parameter base type at the kernel boundary: bool-like
// types become uchar, long long -> long, size_t -> ulong; anything else is kept (rtwtypes names
// come from gc2cl_device.h).
std::string cl_boundary_type(const std::string& type);

}  // namespace gc2cl
