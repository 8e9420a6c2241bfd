#include "translate/kernel_plan.h"

#include <re2/re2.h>

#include <cctype>

#include "translate/code_search.h"

namespace gc2cl {
namespace {

std::string literal_number(std::string token) {
  token = normalise_space(token);
  std::size_t digits = 0;
  while (digits < token.size() && std::isdigit(static_cast<unsigned char>(token[digits])) != 0)
    ++digits;
  if (digits == 0) return "";
  for (std::size_t i = digits; i < token.size(); ++i)
    if (token[i] != 'u' && token[i] != 'U' && token[i] != 'l' && token[i] != 'L') return "";
  std::string n = token.substr(0, digits);
  while (n.size() > 1 && n[0] == '0') n.erase(0, 1);
  return n;
}

std::string const_prefix(bool is_const) { return is_const ? "const " : ""; }

// `coder::gpu_array<real_T, 2>` / `coder::array<real_T, 2U>` (the structure scan's spelling) ->
// its element type and rank.
bool coder_array_type(const std::string& type, std::string* elem, int* rank) {
  static const RE2 k_type("coder\\s*::\\s*(?:gpu_)?array\\s*<\\s*(\\w+)\\s*,\\s*(\\d+)[uU]?\\s*>");
  return RE2::FullMatch(type, k_type, elem, rank) && *rank >= 1 && *rank <= 8;
}

// emxArray_real32_T -> real32_T (the element type of the data pointer): from the struct's
// definition when the export has one (model-suffixed names need it), else from the name.
std::string emx_element_type(const std::string& type, const TypeOracle& types) {
  const std::string prefix = "emxArray_";
  if (type.compare(0, prefix.size(), prefix) != 0) return "";
  const std::string defined = types.emx_data_type(type);
  return defined.empty() ? type.substr(prefix.size()) : defined;
}

// `head(p1, p2, ...)` filled to 100 columns, continuation lines aligned after the '('.
std::string join_params(const std::string& head, const std::vector<std::string>& params) {
  const std::size_t line_start = head.rfind('\n') == std::string::npos ? 0 : head.rfind('\n') + 1;
  const std::string indent(head.size() - line_start + 1, ' ');
  std::string out = head + "(";
  std::size_t col = out.size() - line_start;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string piece = params[i] + (i + 1 < params.size() ? "," : ")");
    if (i > 0 && col + 1 + piece.size() > 100) {
      out += "\n" + indent;
      col = indent.size();
    } else if (i > 0) {
      out += " ";
      ++col;
    }
    out += piece;
    col += piece.size();
  }
  return out;
}

}  // namespace

std::string literal_block(const std::string& config) {
  std::string text = normalise_space(config);
  std::vector<std::string> parts;
  if (text.compare(0, 4, "dim3") == 0) {
    std::size_t open = text.find('(');
    std::size_t close = text.rfind(')');
    if (open == std::string::npos || close == std::string::npos || close < open) return "";
    std::string inside = text.substr(open + 1, close - open - 1);
    std::size_t start = 0;
    for (;;) {
      std::size_t comma = inside.find(',', start);
      parts.push_back(inside.substr(start, comma == std::string::npos ? std::string::npos
                                                                      : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  } else {
    parts.push_back(text);
  }
  if (parts.empty() || parts.size() > 3) return "";
  std::string out;
  for (std::size_t i = 0; i < 3; ++i) {
    std::string n = i < parts.size() ? literal_number(parts[i]) : "1";
    if (n.empty()) return "";
    out += (i ? ", " : "") + n;
  }
  return out;
}

KernelPlan plan_kernel(const Function& kernel, int function_index, const std::string& cl_name,
                       const std::vector<ConstantTableUse>& tables, const TypeOracle& types,
                       const SplitOptions& options, int line) {
  KernelPlan plan;
  plan.function_index = function_index;
  plan.cl_name = cl_name;
  plan.cuda_name = kernel.name;
  plan.cuda_param_count = static_cast<int>(kernel.params.size());

  int scalar_count = 0;
  for (std::size_t i = 0; i < kernel.params.size(); ++i) {
    const Param& p = kernel.params[i];
    BoundaryParam b;
    b.name = p.name;
    b.cuda_type = p.type;
    b.launch_arg = static_cast<int>(i);
    if (p.name.empty()) {
      plan.unsupported.push_back("parameter " + std::to_string(i + 1) + " has no name");
      continue;
    }
    if (p.is_reference) {
      plan.unsupported.push_back("parameter '" + p.name +
                                 "' is a C++ reference, which OpenCL C has no equivalent for");
      continue;
    }
    const ScalarType scalar = classify_scalar(p.type);
    if (scalar.cls == ScalarClass::Half && p.pointer_depth == 0 && !p.is_array) {
      plan.unsupported.push_back("parameter '" + p.name + "' is a half precision scalar (" + p.type +
                                 "): a kernel argument of type half needs cl_khr_fp16");
      continue;
    }
    std::string coder_elem;
    int coder_rank = 0;
    if (coder_array_type(p.type, &coder_elem, &coder_rank)) {
      if (p.pointer_depth != 0 || p.is_array || classify_scalar(coder_elem).cls == ScalarClass::NotScalar ||
          classify_scalar(coder_elem).cls == ScalarClass::Half) {
        plan.unsupported.push_back("parameter '" + p.name + "' is a " + p.type +
                                   " other than by value of a numeric or logical element type");
        continue;
      }
      b.role = ParamRole::CoderArrayData;
      b.name = p.name + "_data";
      b.cl_decl = "__global " + const_prefix(p.is_const) + cl_boundary_type(coder_elem) + " *" + b.name;
      plan.params.push_back(b);
      for (int k = 0; k < coder_rank; ++k) {
        BoundaryParam size = b;
        size.role = ParamRole::CoderArraySize;
        size.name = p.name + "_size" + std::to_string(k);
        size.cl_decl = "const int " + size.name;
        size.host_type = "int";
        size.bytes = 4;
        size.dimension = k;
        plan.params.push_back(size);
      }
      plan.coder_arrays.push_back(CoderArrayParam{p.name, coder_rank});
      continue;
    }
    const std::string emx = emx_element_type(p.type, types);
    if (!emx.empty()) {
      if (p.pointer_depth > 1 || p.is_array) {
        plan.unsupported.push_back("parameter '" + p.name + "' is an array of or pointer to pointers to " +
                                   p.type + " structs");
        continue;
      }
      const bool half = classify_scalar(emx).cls == ScalarClass::Half;
      if (half && p.pointer_depth == 1) {
        plan.unsupported.push_back("parameter '" + p.name +
                                   "' points to a device-resident emxArray of half precision");
        continue;
      }
      if (half) plan.half_emx.push_back(p.name);
      if (p.pointer_depth == 1) {
        // R2019b: a device-resident copy of the struct; its two device pointers become buffers
        // (the host reads them from the struct at launch, gc2cl::resident_emx_data/_size).
        BoundaryParam data = b, size = b;
        data.role = ParamRole::ResidentEmxData;
        data.name = p.name + "_data";
        data.cl_decl = "__global " + const_prefix(p.is_const) + cl_boundary_type(emx) + " *" + data.name;
        size.role = ParamRole::ResidentEmxSize;
        size.name = p.name + "_size";
        size.cl_decl = "__global const int *" + size.name;
        plan.resident_emx_names.push_back(p.name);
        plan.params.push_back(data);
        plan.params.push_back(size);
        continue;
      }
      b.role = ParamRole::EmxData;
      b.name = p.name + "_data";
      b.cl_decl = "__global " + const_prefix(p.is_const) + cl_boundary_type(emx) + " *" + b.name;
      plan.emx_names.push_back(p.name);
      plan.params.push_back(b);
      continue;
    }
    if (p.pointer_depth > 1) {
      plan.unsupported.push_back("parameter '" + p.name + "' is a pointer to a pointer");
      continue;
    }
    if (p.pointer_depth == 1 || p.is_array) {
      if (scalar.cls == ScalarClass::NotScalar && types.is_known_struct(p.type) &&
          types.struct_has_pointers(p.type)) {
        plan.unsupported.push_back("parameter '" + p.name + "' points to struct " + p.type +
                                   ", which holds pointers (device pointers inside structs "
                                   "cannot be passed to OpenCL kernels)");
        continue;
      }
      b.role = ParamRole::Buffer;
      if (p.array_extent.find(']') != std::string::npos) {
        plan.unsupported.push_back("parameter '" + p.name +
                                   "' is a multi-dimensional array; GPU Coder linearises arrays, "
                                   "so this shape is not translated");
        continue;
      }
      if (scalar.cls == ScalarClass::Half) plan.half_buffers.push_back(p.name);
      const std::string declarator = "*" + p.name;
      b.cl_decl = "__global " + const_prefix(p.is_const) + cl_boundary_type(p.type) + " " +
                  declarator;
      plan.params.push_back(b);
      continue;
    }
    if (scalar.cls == ScalarClass::NotScalar) {
      if (!types.is_known_struct(p.type)) {
        plan.unsupported.push_back("parameter '" + p.name + "' has type " + p.type +
                                   ", which is neither a known scalar nor a struct defined in the "
                                   "translation unit or its headers");
        continue;
      }
      if (types.struct_has_pointers(p.type)) {
        plan.unsupported.push_back("parameter '" + p.name + "' passes struct " + p.type +
                                   " by value and that struct holds pointers; only emxArray "
                                   "structs are flattened");
        continue;
      }
      b.role = ParamRole::StructByValue;
      b.cl_decl = const_prefix(p.is_const) + p.type + " " + p.name;
      b.host_type = p.type;
      b.bytes = types.struct_size(p.type) > 0 ? types.struct_size(p.type) : 8;
      plan.params.push_back(b);
      continue;
    }
    b.role = ParamRole::Scalar;
    b.cl_decl = const_prefix(p.is_const) + cl_boundary_type(p.type) + " " + p.name;
    b.host_type = host_scalar_arg_type(p.type, scalar);
    b.bytes = scalar.bytes;
    ++scalar_count;
    plan.params.push_back(b);
  }
  for (const ConstantTableUse& t : tables) {
    BoundaryParam b;
    b.role = ParamRole::ConstantTable;
    b.name = t.name;
    b.cuda_type = t.type;
    b.cl_decl = (t.writable ? "__global " : "__constant ") + cl_boundary_type(t.type) + " *" + t.name;
    b.symbol_bytes = "sizeof(" + t.type + (t.extent.empty() ? "" : "[" + t.extent + "]") + ")";
    plan.params.push_back(b);
  }

  int bytes_unpacked = 0;
  for (const BoundaryParam& b : plan.params) bytes_unpacked += b.bytes;
  const int count_unpacked = static_cast<int>(plan.params.size());

  KernelRecord& r = plan.record;
  r.name = cl_name;
  r.cuda_name = kernel.name;
  r.file = options.relative_path;
  r.line = line;
  r.original_param_count = plan.cuda_param_count;

  if (plan.unsupported.empty() &&
      should_pack(options.target, scalar_count, count_unpacked, bytes_unpacked)) {
    std::vector<PackedScalar> scalars;
    std::vector<BoundaryParam> kept;
    bool slot_placed = false;
    for (const BoundaryParam& b : plan.params) {
      if (b.role != ParamRole::Scalar) {
        kept.push_back(b);
        continue;
      }
      const Param& p = kernel.params[static_cast<std::size_t>(b.launch_arg)];
      scalars.push_back(PackedScalar{b.name, classify_scalar(b.cuda_type)});
      plan.packed_names.push_back(b.name);
      plan.packed_types.push_back(const_prefix(p.is_const) + b.cuda_type);
      plan.packed_launch_args.push_back(b.launch_arg);
      plan.packed_host_types.push_back(b.cuda_type);
      if (!slot_placed) {
        BoundaryParam slot;
        slot.role = ParamRole::PackedSlot;
        slot.name = "gc2cl_args";
        slot.cl_decl = "__global const " + cl_name + "_args *gc2cl_args";
        kept.push_back(slot);
        slot_placed = true;
      }
    }
    plan.params = kept;
    plan.packed = true;
    plan.layout = layout_packed_struct(cl_name + "_args", scalars);
  }
  int bytes = 0;
  for (const BoundaryParam& b : plan.params) bytes += b.bytes;
  r.param_count = static_cast<int>(plan.params.size());
  r.param_bytes = bytes;
  r.packed = plan.packed;
  const TargetProfile& t = options.target;
  r.exceeds_target_limits = (t.max_kernel_args > 0 && r.param_count > t.max_kernel_args) ||
                            (t.max_parameter_size > 0 && r.param_bytes > t.max_parameter_size);
  if (plan.unsupported.empty()) {
    r.status = "translated";
    r.cl_file = options.cl_file;
  } else {
    r.status = "unsupported";
    r.reason = plan.unsupported.front();
  }
  return plan;
}

std::string kernel_signature_cl(const KernelPlan& plan) {
  std::string head = "__kernel ";
  if (!plan.reqd_work_group_size.empty())
    head += "__attribute__((reqd_work_group_size(" + plan.reqd_work_group_size + ")))\n";
  head += "void " + plan.cl_name;
  std::vector<std::string> params;
  for (const BoundaryParam& b : plan.params) params.push_back(b.cl_decl);
  if (params.empty()) return head + "(void)";
  return join_params(head, params);
}

std::string kernel_unpack_prologue(const KernelPlan& plan, const std::string& indent) {
  if (!plan.packed) return "";
  std::string s;
  for (std::size_t i = 0; i < plan.packed_names.size(); ++i)
    s += "\n" + indent + plan.packed_types[i] + " " + plan.packed_names[i] + " = gc2cl_args->" +
         plan.packed_names[i] + ";";
  return s;
}

}  // namespace gc2cl
