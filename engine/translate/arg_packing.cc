#include "translate/arg_packing.h"

#include <algorithm>

namespace gc2cl {

PackedLayout layout_packed_struct(const std::string& struct_name,
                                  const std::vector<PackedScalar>& scalars) {
  PackedLayout layout;
  layout.struct_name = struct_name;
  std::vector<PackedScalar> sorted = scalars;
  std::stable_sort(sorted.begin(), sorted.end(), [](const PackedScalar& a, const PackedScalar& b) {
    return a.type.bytes > b.type.bytes;
  });
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    PackedMember m;
    m.name = sorted[i].name;
    m.cl_type = sorted[i].type.cl_type;
    m.cpp_type = (sorted[i].type.cpp_type == "float" || sorted[i].type.cpp_type == "double")
                     ? sorted[i].type.cpp_type
                     : "std::" + sorted[i].type.cpp_type;
    m.bytes = sorted[i].type.bytes;
    layout.members.push_back(m);
    layout.align = std::max(layout.align, m.bytes);
  }
  int offset = 0;
  for (PackedMember& m : layout.members) {
    m.offset = offset;
    offset += m.bytes;
  }
  const int padded = (offset + layout.align - 1) / layout.align * layout.align;
  if (padded > offset) {
    PackedMember pad;
    pad.name = "gc2cl_pad0";
    pad.cl_type = "uchar";
    pad.cpp_type = "std::uint8_t";
    pad.bytes = padded - offset;
    pad.offset = offset;
    pad.is_padding = true;
    layout.members.push_back(pad);
  }
  layout.size = padded;
  return layout;
}

std::string packed_struct_cl(const PackedLayout& layout) {
  std::string s = "/* Scalar arguments of " +
                  layout.struct_name.substr(0, layout.struct_name.size() - 5) +
                  ", packed into one buffer (same layout as the host struct). */\n";
  s += "typedef struct {\n";
  for (const PackedMember& m : layout.members) {
    s += "  " + m.cl_type + " " + m.name;
    if (m.is_padding) s += "[" + std::to_string(m.bytes) + "]";
    s += ";  /* offset " + std::to_string(m.offset) + " */\n";
  }
  s += "} " + layout.struct_name + ";\n";
  s += "typedef char " + layout.struct_name + "_size_check[(sizeof(" + layout.struct_name +
       ") == " + std::to_string(layout.size) + ") ? 1 : -1];\n";
  return s;
}

std::string packed_struct_cpp(const PackedLayout& layout) {
  std::string s = "struct " + layout.struct_name + " {\n";
  for (const PackedMember& m : layout.members) {
    s += "  " + m.cpp_type + " " + m.name;
    if (m.is_padding) s += "[" + std::to_string(m.bytes) + "]";
    s += ";\n";
  }
  s += "};\n";
  s += "static_assert(sizeof(" + layout.struct_name + ") == " + std::to_string(layout.size) +
       ", \"" + layout.struct_name + " must match its OpenCL twin\");\n";
  return s;
}

bool should_pack(const TargetProfile& target, int scalar_count, int arg_count_unpacked,
                 int arg_bytes_unpacked) {
  if (scalar_count == 0) return false;
  switch (target.packing) {
    case PackingPolicy::Never:
      return false;
    case PackingPolicy::Always:
      return true;
    case PackingPolicy::OverLimit:
      return (target.max_kernel_args > 0 && arg_count_unpacked > target.max_kernel_args) ||
             (target.max_parameter_size > 0 && arg_bytes_unpacked > target.max_parameter_size);
  }
  return false;
}

}  // namespace gc2cl
