// The argument-packing generator: a kernel's scalar parameters become one struct with the same
// layout in the .cl and the .cpp (fixed-width members sorted by alignment, explicit tail padding,
// a size check on both sides); the kernel unpacks it into locals with the original names.
#pragma once
#include <string>
#include <vector>

#include "target_profile.h"
#include "translate/type_map.h"

namespace gc2cl {

struct PackedMember {
  std::string name;       // the original parameter name, or gc2cl_pad<N>
  std::string cl_type;    // "int", "double", "uchar"
  std::string cpp_type;   // "std::int32_t", "double", "std::uint8_t"
  int bytes = 0;          // total bytes (padding arrays: the array length)
  int offset = 0;
  bool is_padding = false;
};

struct PackedScalar {     // input: one scalar parameter in declaration order
  std::string name;
  ScalarType type;
};

struct PackedLayout {
  std::string struct_name;              // "<kernel>_args"
  std::vector<PackedMember> members;    // in layout order, padding included
  int size = 0;                         // sizeof(struct) on both sides
  int align = 1;
};

// Members sorted by size descending (stable), so no interior padding is needed; explicit tail
// padding rounds the size up to the largest alignment.
PackedLayout layout_packed_struct(const std::string& struct_name,
                                  const std::vector<PackedScalar>& scalars);

// `typedef struct { ... } NAME; typedef char NAME_size_check[...];` for the .cl.
std::string packed_struct_cl(const PackedLayout& layout);
// `struct NAME { ... }; static_assert(sizeof(NAME) == K, ...);` (+ offsetof checks) for the .cpp.
std::string packed_struct_cpp(const PackedLayout& layout);

// Whether a kernel with these boundary figures is packed under `target`'s policy.
bool should_pack(const TargetProfile& target, int scalar_count, int arg_count_unpacked,
                 int arg_bytes_unpacked);

}  // namespace gc2cl
