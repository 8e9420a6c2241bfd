#include "verify/entry_point.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include <re2/re2.h>

#include "file_bytes.h"
#include "rules/error_codes.h"
#include "source_text.h"
#include "structure.h"
#include "verify/export_layout.h"

namespace fs = std::filesystem;

namespace gc2cl {

namespace {

struct TypeRow {
  const char* name;
  ElemType type;
  int lanes;  // 2 for complex
};
const TypeRow k_types[] = {
    {"real_T", ElemType::F64, 1},     {"double", ElemType::F64, 1},     {"real64_T", ElemType::F64, 1},
    {"real32_T", ElemType::F32, 1},   {"float", ElemType::F32, 1},      {"creal_T", ElemType::F64, 2},
    {"creal32_T", ElemType::F32, 2},  {"int8_T", ElemType::I8, 1},      {"char_T", ElemType::I8, 1},
    {"uint8_T", ElemType::U8, 1},     {"int16_T", ElemType::I16, 1},    {"uint16_T", ElemType::U16, 1},
    {"int32_T", ElemType::I32, 1},    {"int", ElemType::I32, 1},        {"uint32_T", ElemType::U32, 1},
    {"unsigned int", ElemType::U32, 1}, {"int64_T", ElemType::I64, 1},  {"uint64_T", ElemType::U64, 1},
    {"boolean_T", ElemType::Bool, 1}, {"bool", ElemType::Bool, 1},    {"real16_T", ElemType::F16, 1},
    {"__half", ElemType::F16, 1},     {"unsigned long long int", ElemType::U64, 1},
    {"unsigned long long", ElemType::U64, 1}, {"long long int", ElemType::I64, 1},
    {"long long", ElemType::I64, 1},  {"unsigned char", ElemType::U8, 1}, {"signed char", ElemType::I8, 1},
    {"short", ElemType::I16, 1},      {"unsigned short", ElemType::U16, 1}, {"uint64_t", ElemType::U64, 1},
    {"int64_t", ElemType::I64, 1},    {"uint32_t", ElemType::U32, 1},   {"int32_t", ElemType::I32, 1},
};

constexpr std::uint64_t k_open_extent = 4096;  // elements of a `T x[]` parameter

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string file_text(const fs::path& path) {
  std::string text;
  return read_file(path.string(), &text) ? text : std::string();
}

// The export's files that parameters are looked up in, read once for all its entry points:
// the headers at its top (by name) and every .cu/.cpp/.c below it.
struct ExportTexts {
  std::string dir;
  std::vector<std::pair<fs::path, std::string>> headers;
  std::vector<std::string> sources;
};

ExportTexts read_export_texts(const std::string& export_dir) {
  ExportTexts t;
  t.dir = export_dir;
  std::error_code ec;
  for (const std::string& folder : source_folder_paths(export_dir, export_dir)) {
    std::vector<std::pair<fs::path, std::string>> here;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->is_regular_file(ec) && it->path().extension() == ".h") here.push_back({it->path(), ""});
    }
    std::sort(here.begin(), here.end());
    t.headers.insert(t.headers.end(), here.begin(), here.end());
  }
  for (auto& h : t.headers) h.second = file_text(h.first);
  std::vector<fs::path> sources;
  for (fs::recursive_directory_iterator it(export_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string ext = it->path().extension().string();
    if (it->is_regular_file(ec) && (ext == ".cu" || ext == ".cpp" || ext == ".c")) sources.push_back(it->path());
  }
  std::sort(sources.begin(), sources.end());
  for (const fs::path& f : sources) t.sources.push_back(file_text(f));
  return t;
}

// Largest N in `name[N]` anywhere in the export's sources (example main, kernel parameters); else
// the elements of its device buffer, `cudaMalloc(&gpu_name, BYTES)` or GPU Coder's
// `mwCudaMalloc(&gpu_name, static_cast<uint64_T>(N * sizeof(T)))`; else 0.
std::uint64_t declared_capacity(const ExportTexts& files, const std::string& name, std::size_t elem_bytes) {
  const RE2 decl("\\b" + name + "\\s*\\[\\s*(\\d+)\\s*\\]");
  const RE2 alloc("(?:mw)?cudaMalloc\\(\\s*&gpu_" + name +
                  "\\s*,\\s*(?:static_cast<\\w+>\\(\\s*)?(\\d+)U?L*(\\s*\\*\\s*sizeof)?");
  std::uint64_t best = 0, allocated = 0;
  for (const std::string& text : files.sources) {
    re2::StringPiece in(text);
    std::uint64_t n = 0;
    while (RE2::FindAndConsume(&in, decl, &n)) best = std::max(best, n);
    in = text;
    std::string times;
    while (RE2::FindAndConsume(&in, alloc, &n, &times)) {
      allocated = std::max(allocated, times.empty() ? n / std::max<std::size_t>(elem_bytes, 1) : n);
    }
  }
  return best != 0 ? best : allocated;
}

// Which dimensions of a parameter's size the entry point's source reads (`x->size[k]` for an
// emxArray, `x_size[k]` for a *_data input), and the largest k + 1.
std::vector<bool> dims_read(const std::string& source, const std::string& size_expr, int* rank) {
  const RE2 use("\\b" + size_expr + "\\s*\\[\\s*(\\d)\\s*\\]");
  std::vector<bool> read(10, false);
  re2::StringPiece in(source);
  int k = 0;
  *rank = 0;
  while (RE2::FindAndConsume(&in, use, &k)) {
    read[static_cast<std::size_t>(k)] = true;
    *rank = std::max(*rank, k + 1);
  }
  return read;
}

// The emxArray type of a cell array's element, `struct cell_wrap_N { emxArray_T *f1; }` (GPU Coder's
// wrapper of one cell); "" when `type` is not such a struct.
std::string cell_element(const ExportTexts& files, const std::string& type) {
  const RE2 body("struct\\s+" + type + "\\s*\\{\\s*(emxArray_\\w+)\\s*\\*\\s*f1\\s*;\\s*\\}");
  for (const auto& h : files.headers) {
    std::string inner;
    if (RE2::PartialMatch(h.second, body, &inner)) return inner;
  }
  return "";
}

// The element type of `struct emxArray_T { T *data; int32_T *size; int32_T allocatedSize;
// int32_T numDimensions; ... }` in the export's headers; "" when the struct is not of that shape.
std::string emx_element(const ExportTexts& files, const std::string& type) {
  const RE2 body("struct\\s+" + type + "\\s*\\{([^}]*)\\}");
  const RE2 data("(\\w+)\\s*\\*\\s*data\\s*;");
  for (const auto& h : files.headers) {
    const std::string& text = h.second;
    std::string fields, elem;
    if (!RE2::PartialMatch(text, body, &fields)) continue;
    if (!RE2::PartialMatch(fields, data, &elem) ||
        !RE2::PartialMatch(fields, "int32_T\\s*\\*\\s*size\\s*;") ||
        !RE2::PartialMatch(fields, "\\ballocatedSize\\s*;") ||
        !RE2::PartialMatch(fields, "\\bnumDimensions\\s*;")) {
      return "";
    }
    return elem;
  }
  return "";
}

// The value of `#define NAME (N)` / `#define NAME N` in the export's headers, for array extents
// written with a macro; false when there is none.
bool macro_value(const ExportTexts& files, const std::string& name, std::uint64_t* value) {
  const RE2 define("#\\s*define\\s+" + name + "\\s+\\(?\\s*(\\d+)U?\\s*\\)?\\s*(?:\\n|$)");
  for (const auto& h : files.headers) {
    std::string digits;
    if (RE2::PartialMatch(h.second, define, &digits)) {
      *value = std::stoull(digits);
      return true;
    }
  }
  return false;
}

// `[7][3]` (digits or macros) as an element count; false when a part is neither.
bool field_extent(const ExportTexts& files, const std::string& brackets, std::uint64_t* count) {
  static const RE2 part("\\[\\s*(\\w+)\\s*\\]");
  re2::StringPiece in(brackets);
  std::string v;
  *count = 1;
  while (RE2::Consume(&in, part, &v)) {
    std::uint64_t n = 0;
    if (v.find_first_not_of("0123456789") == std::string::npos) n = std::stoull(v);
    else if (!macro_value(files, v, &n)) return false;
    *count *= n;
  }
  return in.empty();
}

// The body of struct `name` (a struct tag, or a typedef of one) in the export's headers.
bool struct_body(const ExportTexts& files, const std::string& name, std::string* body) {
  const RE2 tagged("typedef\\s+struct\\s+(\\w+)\\s+" + name + "\\s*;");
  std::string tag;
  for (const auto& h : files.headers) {
    if (RE2::PartialMatch(h.second, tagged, &tag)) break;
  }
  for (const auto& h : files.headers) {
    if (h.second.find(name) == std::string::npos && (tag.empty() || h.second.find(tag) == std::string::npos)) continue;
    const SourceText text(h.first.filename().string(), std::string(h.second));
    for (const TypeBlock& t : scan_structure(text).types) {
      if (t.name != name && (tag.empty() || t.name != tag)) continue;
      const std::string decl = text.code_view().substr(t.decl.begin, t.decl.end - t.decl.begin);
      const std::size_t open = decl.find('{'), close = decl.rfind('}');
      if (decl.find("struct") == std::string::npos || open == std::string::npos || close < open) continue;
      *body = decl.substr(open + 1, close - open - 1);
      return true;
    }
  }
  return false;
}

// Appends the leaves of struct `name` under `prefix` to *out; false (with *why) for a field verify
// cannot read and write by value (a pointer, an emxArray, an extent it cannot evaluate).
bool flatten_struct(const ExportTexts& files, const std::string& name, const std::string& prefix, int depth,
                    std::vector<EntryParam::Leaf>* out, std::string* why) {
  std::string body;
  if (depth > 8 || !struct_body(files, name, &body)) {
    *why = "no definition of struct '" + name + "' in the export's headers";
    return false;
  }
  static const RE2 field("^\\s*(\\w+(?:\\s+\\w+)?)\\s+(\\w+)\\s*((?:\\[[^\\]]*\\]\\s*)*)$");
  std::size_t pos = 0;
  bool any = false;
  while (pos < body.size()) {
    std::size_t semicolon = body.find(';', pos);
    if (semicolon == std::string::npos) semicolon = body.size();
    const std::string part = body.substr(pos, semicolon - pos);
    pos = semicolon + 1;
    if (part.find_first_not_of(" \t\r\n") == std::string::npos) continue;
    std::string type, member, brackets;
    if (!RE2::FullMatch(part, field, &type, &member, &brackets)) {
      *why = "field '" + part.substr(part.find_first_not_of(" \t\r\n")) + "' of '" + name +
             "' is not a value or a fixed array";
      return false;
    }
    std::uint64_t count = 1;
    if (!field_extent(files, brackets, &count)) {
      *why = "field '" + member + "' of '" + name + "' has extent " + brackets;
      return false;
    }
    ElemType elem;
    int lanes = 1;
    const std::string path = prefix + "." + member;
    if (elem_type_of(type, &elem, &lanes)) {
      out->push_back({path, elem, count * static_cast<std::uint64_t>(lanes)});
    } else if (count == 1 || count <= 64) {
      // A nested struct (or a small array of them): its leaves, element by element.
      for (std::uint64_t k = 0; k < count; ++k) {
        const std::string at = brackets.empty() ? path : path + "[" + std::to_string(k) + "]";
        if (!flatten_struct(files, type, at, depth + 1, out, why)) return false;
      }
    } else {
      *why = "field '" + member + "' of '" + name + "' is an array of " + std::to_string(count) + " structs";
      return false;
    }
    any = true;
  }
  if (!any) *why = "struct '" + name + "' has no fields";
  return any;
}

std::uint64_t extent_count(const std::string& extent, bool* ok) {
  std::uint64_t count = 1;
  std::size_t pos = 0;
  *ok = true;
  while (pos <= extent.size()) {
    std::size_t end = extent.find("][", pos);
    if (end == std::string::npos) end = extent.size();
    const std::string part = extent.substr(pos, end - pos);
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos) {
      *ok = false;
      return 0;
    }
    count *= std::stoull(part);
    pos = end + 2;
  }
  return count;
}

bool is_helper_header(const std::string& stem) {
  for (const char* tail : {"_types", "_initialize", "_terminate", "_data", "_emxAPI", "_emxutil",
                           "_rtwutil", "_api", "_mex"}) {
    if (ends_with(stem, tail)) return true;
  }
  return stem == "rtwtypes" || stem == "rt_nonfinite" || stem == "rtGetInf" || stem == "rtGetNaN" ||
         stem.rfind("MW", 0) == 0 || stem == "main";
}

// The parameters the entry point hands to a kernel launch as they are (`k<<<g, b>>>(x, ...)`):
// MEX code built for gpuArray inputs and outputs takes device pointers.
std::set<std::string> launched_directly(const std::string& source, const std::string& entry) {
  std::set<std::string> names;
  const SourceText text("entry.cu", source);
  const Structure st = scan_structure(text);
  for (const Launch& l : st.launches) {
    if (l.enclosing_function < 0 || st.functions[static_cast<std::size_t>(l.enclosing_function)].name != entry) continue;
    for (const std::string& a : l.args) names.insert(a);
  }
  return names;
}

// The dimensions of a *_data input: those the code reads (`x_size[k]`) take the run's length;
// one it does not read takes the constant it is multiplied by where the element count is formed
// (`x_size[0] * 4` copies an N-by-4 input), the others 1.
std::vector<int> var_dims(const std::string& source, const std::string& base, int rank) {
  int used = 0;
  const std::vector<bool> read = dims_read(source, base + "_size", &used);
  std::vector<int> dims;
  int unread = 0;
  for (int d = 0; d < rank; ++d) {
    dims.push_back(used == 0 || read[static_cast<std::size_t>(d)] ? -1 : 1);
    unread += dims.back() == 1 ? 1 : 0;
  }
  int factor = 0;
  if (unread == 1 &&
      RE2::PartialMatch(source, "\\b" + base + "_size\\s*\\[\\s*\\d\\s*\\]\\s*\\*\\s*(\\d+)\\b", &factor) &&
      factor > 1) {
    for (int& d : dims) d = d == 1 ? factor : d;
  }
  return dims;
}

// The `arguments` block defaults GPU Coder leaves in comments, by parameter name: a number, a
// row of numbers in brackets, true or false.
std::map<std::string, std::vector<double>> argument_defaults(const std::string& source) {
  std::map<std::string, std::vector<double>> out;
  static const RE2 line("//\\s*'\\w+:\\d+'\\s+(\\w+)\\s+\\([^)\\n]*\\)[^=\\n]*=\\s*([^\\n]+)");
  re2::StringPiece in(source);
  std::string name, value;
  while (RE2::FindAndConsume(&in, line, &name, &value)) {
    std::string v = value;
    while (!v.empty() && (v.back() == ' ' || v.back() == '\r' || v.back() == ';')) v.pop_back();
    if (!v.empty() && v.front() == '[' && v.back() == ']') v = v.substr(1, v.size() - 2);
    std::vector<double> numbers;
    std::size_t pos = 0;
    bool ok = !v.empty();
    while (ok && pos < v.size()) {
      while (pos < v.size() && (v[pos] == ' ' || v[pos] == ',')) ++pos;
      if (pos >= v.size()) break;
      if (v.compare(pos, 4, "true") == 0) { numbers.push_back(1); pos += 4; continue; }
      if (v.compare(pos, 5, "false") == 0) { numbers.push_back(0); pos += 5; continue; }
      char* end = nullptr;
      const double d = std::strtod(v.c_str() + pos, &end);
      if (end == v.c_str() + pos) ok = false;
      else { numbers.push_back(d); pos = static_cast<std::size_t>(end - v.c_str()); }
    }
    if (ok && !numbers.empty()) out[name] = numbers;
  }
  return out;
}

EntryPoint classify(const Function& f, const std::string& header, const SourceText& text,
                    const ExportTexts& files) {
  EntryPoint e;
  e.name = f.name;
  e.header = header;
  e.line = text.line_col(f.name_span.begin).line;
  e.return_type = f.return_type;
  // An export macro before the type (CODEGEN_EXPORT_SYM void) is not part of it.
  RE2::GlobalReplace(&e.return_type, "^(?:[A-Z][A-Z0-9_]*\\s+)+", "");
  int lanes = 1;
  if (e.return_type != "void" && !elem_type_of(e.return_type, &e.return_elem, &lanes)) {
    e.unsupported = "returns '" + e.return_type + "', which verify cannot compare";
  }
  // The entry point's own TU, where the sizes of its parameters are read.
  std::string source;
  for (const std::string& folder : source_folder_paths(files.dir, files.dir)) {
    source = file_text(fs::path(folder) / (fs::path(header).stem().string() + ".cu"));
    if (!source.empty()) break;
  }
  const std::set<std::string> on_device = launched_directly(source, f.name);
  const std::map<std::string, std::vector<double>> defaults = argument_defaults(source);
  std::map<std::string, int> by_name;
  for (const Param& p : f.params) {
    EntryParam q;
    lanes = 1;
    q.name = p.name;
    q.c_type = p.type;
    if (const auto d = defaults.find(p.name); d != defaults.end()) q.defaults = d->second;
    q.extent = p.array_extent;
    q.pointer_depth = p.pointer_depth;
    by_name[p.name] = static_cast<int>(e.params.size());
    if ((p.type == "emlrtStack" && p.pointer_depth == 1 && !p.is_array) ||
        (p.type == "emlrtCTX" && p.pointer_depth == 0 && !p.is_array)) {
      // A MEX entry point's `const emlrtStack *sp` (or context): the stand-in emlrt.h's zeroed
      // record, as MATLAB's runtime would hand it in.
      q.role = EntryParam::Role::Workspace;
      q.count = 0;
    } else if (p.type == "emlrtStack" || p.type == "emlrtCTX") {
      e.unsupported = "parameter '" + p.name + "' is an " + p.type + " passed in an unexpected form";
    } else if (p.type.rfind("emxArray_", 0) == 0) {
      q.data_type = emx_element(files, p.type);
      // A cell array of arrays (emxArray of cell_wrap_N): its elements' own emxArray type.
      const std::string cell = q.data_type.empty() ? "" : cell_element(files, q.data_type);
      if (!cell.empty()) {
        q.cell_type = q.data_type;
        q.data_type = emx_element(files, cell);
      }
      const bool sized_by_code =
          RE2::PartialMatch(source, "\\b\\w*emxEnsureCapacity\\w*\\(\\s*" + p.name + "\\s*,");
      if (!q.cell_type.empty() && (p.is_const || !sized_by_code)) {
        e.unsupported = "parameter '" + p.name + "' is a cell array input (only cell array outputs are driven)";
      } else if (p.pointer_depth != 1 || p.is_array || q.data_type.empty() ||
          !elem_type_of(q.data_type, &q.elem, &lanes)) {
        e.unsupported = "parameter '" + p.name + "' is an emxArray of '" +
                        (q.data_type.empty() ? p.type : q.data_type) +
                        "' (only emxArrays, and cell arrays of them, of numbers, logicals and complex numbers are driven)";
      } else {
        int rank = 0;
        const std::vector<bool> read = dims_read(source, p.name + "\\s*->\\s*size", &rank);
        const bool any = rank > 0;
        q.role = p.is_const       ? EntryParam::Role::EmxIn
                 : sized_by_code ? EntryParam::Role::EmxOut
                                 : EntryParam::Role::EmxInOut;
        // An output the code sizes through size[0] alone is one-dimensional (emxInit_T(&y, 1)):
        // with a second, zero size its emxEnsureCapacity would allocate nothing.
        const int dims = q.role == EntryParam::Role::EmxOut && rank == 1 ? 1 : std::max(rank, 2);
        for (int d = 0; d < dims; ++d) q.dims.push_back(!any || read[d] ? -1 : 1);
        q.count = static_cast<std::uint64_t>(lanes);
      }
    } else if (std::string elem, rank_text;
               RE2::FullMatch(p.type, "coder\\s*::\\s*array\\s*<\\s*(\\w+)\\s*,\\s*(\\d+)[uU]?\\s*>", &elem,
                              &rank_text)) {
      // A `coder::array<T, N> &` (R2020b+ C++): driven like an emxArray, through its members.
      q.coder_array = true;
      q.data_type = elem;
      const int rank = std::stoi(rank_text);
      if (!p.is_reference || p.pointer_depth != 0 || p.is_array || rank < 1 || rank > 8 ||
          !elem_type_of(elem, &q.elem, &lanes)) {
        e.unsupported = "parameter '" + p.name + "' is a " + p.type +
                        " other than by reference to numbers, logicals or complex numbers";
      } else {
        const bool sized_by_code = RE2::PartialMatch(source, "\\b" + p.name + "\\s*\\.\\s*set_size\\s*\\(");
        q.role = p.is_const       ? EntryParam::Role::EmxIn
                 : sized_by_code ? EntryParam::Role::EmxOut
                                 : EntryParam::Role::EmxInOut;
        const RE2 use("\\b" + p.name + "\\s*\\.\\s*size\\s*\\(\\s*(\\d)[uU]?\\s*\\)");
        std::vector<bool> read(10, false);
        re2::StringPiece in(source);
        int k = 0;
        bool any = false;
        while (RE2::FindAndConsume(&in, use, &k)) any = read[static_cast<std::size_t>(k)] = true;
        for (int d = 0; d < rank; ++d) q.dims.push_back(!any || read[static_cast<std::size_t>(d)] ? -1 : 1);
        q.count = static_cast<std::uint64_t>(lanes);
      }
    } else if (p.pointer_depth == 1 && !p.is_const && !p.is_array &&
               p.type.find("Stack") != std::string::npos) {
      q.role = EntryParam::Role::Workspace;  // GPU Coder's large-stack struct, passed as SD
      q.count = 0;
    } else if (std::string why; !elem_type_of(p.type, &q.elem, &lanes) &&
               !flatten_struct(files, p.type, "", 0, &q.fields, &why)) {
      e.unsupported = "parameter '" + p.name + "' has type '" + p.type + "': " + why;
    } else if (p.is_reference || p.pointer_depth > 1 || (p.pointer_depth == 1 && p.is_array)) {
      e.unsupported = "parameter '" + p.name + "' is neither a value, an array nor a pointer to one value";
    } else if (p.is_array && p.array_extent.empty() && !ends_with(p.name, "_data")) {
      // `T x[]` sized by another parameter (`n`): k_open_extent elements, more than any count
      // the generated integers (at most 100) can ask for.
      q.role = p.is_const ? EntryParam::Role::ArrayIn : EntryParam::Role::InOut;
      q.count = k_open_extent * static_cast<std::uint64_t>(lanes);
      q.extent = std::to_string(k_open_extent);
    } else if (p.is_array && p.array_extent.empty()) {
      q.role = p.is_const ? EntryParam::Role::VarIn : EntryParam::Role::DataOut;
      q.count = declared_capacity(files, p.name, elem_info(q.elem).bytes * lanes);
      if (q.count == 0) q.count = p.is_const ? k_open_extent : std::uint64_t{1} << 20;
      q.count *= static_cast<std::uint64_t>(lanes);
    } else if (p.is_array) {
      bool ok = false;
      q.count = extent_count(p.array_extent, &ok) * static_cast<std::uint64_t>(lanes);
      if (!ok) e.unsupported = "parameter '" + p.name + "' has extent [" + p.array_extent + "]";
      q.role = p.is_const ? EntryParam::Role::ArrayIn : EntryParam::Role::InOut;
    } else if (p.pointer_depth == 1) {
      // `const struct0_T *x`: GPU Coder passes a struct input by pointer, one record.
      if (p.is_const && q.fields.empty()) {
        e.unsupported = "parameter '" + p.name + "' is a const pointer of unknown extent";
      }
      q.role = p.is_const ? EntryParam::Role::ArrayIn : EntryParam::Role::InOut;
      q.count = static_cast<std::uint64_t>(lanes);
    } else {
      q.role = EntryParam::Role::ScalarIn;
      q.count = static_cast<std::uint64_t>(lanes);
    }
    if (on_device.count(p.name) != 0 && (p.is_array || p.pointer_depth > 0)) {  // scalars go by value
      if ((q.role == EntryParam::Role::ArrayIn || q.role == EntryParam::Role::InOut) && !q.extent.empty() &&
          q.fields.empty()) {
        q.on_device = true;
      } else if (e.unsupported.empty()) {
        e.unsupported = "parameter '" + p.name + "' goes to a kernel as it is (a device pointer), which verify drives only for arrays";
      }
    }
    e.params.push_back(q);
    if (!e.unsupported.empty()) return e;
  }
  // Pair each *_data parameter with its *_size: an output's becomes an output too, an input's is
  // read from the input file with it.
  for (std::size_t i = 0; i < e.params.size(); ++i) {
    EntryParam& d = e.params[i];
    if (d.role != EntryParam::Role::DataOut && d.role != EntryParam::Role::VarIn) continue;
    const bool input = d.role == EntryParam::Role::VarIn;
    const std::string base = d.name.substr(0, d.name.size() - 5);
    const auto s = by_name.find(base + "_size");
    if (input && s == by_name.end()) {  // no sizes beside it: sized by another parameter, like `T x[]`
      d.role = EntryParam::Role::ArrayIn;
      d.extent = std::to_string(d.count / static_cast<std::uint64_t>(d.c_type.rfind("creal", 0) == 0 ? 2 : 1));
      continue;
    }
    if (s == by_name.end() || e.params[s->second].elem != ElemType::I32 ||
        e.params[s->second].extent.empty() ||
        e.params[s->second].role != (input ? EntryParam::Role::ArrayIn : EntryParam::Role::InOut) ||
        (e.params[s->second].c_type != "int32_T" && e.params[s->second].c_type != "int")) {
      e.unsupported = (input ? "input '" : "output '") + d.name + "' has no " +
                      (input ? "const int32_T " : "int32_T ") + base + "_size[K] beside it";
      return e;
    }
    EntryParam& z = e.params[s->second];
    d.size_param = s->second;
    if (input) {
      z.role = EntryParam::Role::SizeIn;
      d.dims = var_dims(source, base, static_cast<int>(z.count));
    } else {
      z.role = EntryParam::Role::SizeOut;
    }
  }
  return e;
}

}  // namespace

ElemInfo elem_info(ElemType t) {
  switch (t) {
    case ElemType::F64: return {t, 8, true, true};
    case ElemType::F32: return {t, 4, true, true};
    case ElemType::I8: return {t, 1, false, true};
    case ElemType::U8: return {t, 1, false, false};
    case ElemType::I16: return {t, 2, false, true};
    case ElemType::U16: return {t, 2, false, false};
    case ElemType::I32: return {t, 4, false, true};
    case ElemType::U32: return {t, 4, false, false};
    case ElemType::I64: return {t, 8, false, true};
    case ElemType::U64: return {t, 8, false, false};
    case ElemType::Bool: return {t, 1, false, false};
    case ElemType::F16: return {t, 2, true, true};
  }
  return {t, 8, true, true};
}

const char* elem_name(ElemType t) {
  static const char* names[] = {"double", "single", "int8", "uint8", "int16", "uint16",
                                "int32", "uint32", "int64", "uint64", "logical", "half"};
  return names[static_cast<int>(t)];
}

bool elem_type_of(const std::string& c_type, ElemType* out, int* lanes) {
  for (const TypeRow& r : k_types) {
    if (c_type == r.name) {
      *out = r.type;
      *lanes = r.lanes;
      return true;
    }
  }
  return false;
}

std::string project_name(const std::string& export_dir) {
  std::error_code ec;
  std::string project;
  for (const std::string& folder : source_folder_paths(export_dir, export_dir)) {
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string stem = it->path().stem().string();
      if (it->path().extension() == ".h" && ends_with(stem, "_initialize") && project.empty()) {
        project = stem.substr(0, stem.size() - 11);
      }
    }
  }
  return project;
}

namespace {
// The entry points an export names itself, for one generated with several: its example main calls
// `main_NAME()` for each (lib/exe targets), its MEX gateway declares `NAME_api` for each.
std::set<std::string> named_entry_points(const ExportTexts& files) {
  std::set<std::string> names;
  static const RE2 example_call("\\bmain_(\\w+)\\s*\\(\\s*\\)\\s*;");
  static const RE2 api("\\bvoid\\s+(\\w+)_api\\s*\\(");
  for (const std::string& text : files.sources) {
    re2::StringPiece in(text);
    std::string name;
    while (RE2::FindAndConsume(&in, example_call, &name)) names.insert(name);
  }
  for (const auto& h : files.headers) {
    if (h.first.filename().string().rfind("_coder_", 0) != 0) continue;
    re2::StringPiece in(h.second);
    std::string name;
    while (RE2::FindAndConsume(&in, api, &name)) names.insert(name);
  }
  return names;
}
}  // namespace

std::vector<EntryPoint> find_model_entry_points(const std::string& export_dir) {
  std::vector<EntryPoint> found;
  const ExportTexts files = read_export_texts(export_dir);
  for (const auto& [h, bytes] : files.headers) {
    const std::string model = h.stem().string();
    const RE2 step("\\bvoid\\s+" + model + "_step\\s*\\(\\s*(?:void)?\\s*\\)\\s*;");
    const RE2 inports("\\bextern\\s+(?:struct\\s+)?(ExtU_" + model + "_T)\\s+" + model + "_U\\s*;");
    const RE2 outports("\\bextern\\s+(?:struct\\s+)?(ExtY_" + model + "_T)\\s+" + model + "_Y\\s*;");
    std::string u_type, y_type;
    if (!RE2::PartialMatch(bytes, step) || !RE2::PartialMatch(bytes, inports, &u_type) ||
        !RE2::PartialMatch(bytes, outports, &y_type))
      continue;
    EntryPoint e;
    e.name = model;
    e.header = h.filename().string();
    e.model_step = true;
    e.return_type = "void";
    const SourceText text(h.filename().string(), std::string(bytes));
    e.line = 1;
    for (const Function& f : scan_structure(text).functions)
      if (f.name == model + "_step") e.line = text.line_col(f.name_span.begin).line;
    auto port = [&](const std::string& type, const std::string& global, EntryParam::Role role) {
      EntryParam q;
      q.name = global;
      q.c_type = type;
      q.global_name = global;
      q.role = role;
      q.count = 1;
      std::string why;
      if (!flatten_struct(files, type, "", 0, &q.fields, &why) && e.unsupported.empty())
        e.unsupported = "the model's " + global + ": " + why;
      e.params.push_back(std::move(q));
    };
    port(u_type, model + "_U", EntryParam::Role::ArrayIn);
    port(y_type, model + "_Y", EntryParam::Role::InOut);
    found.push_back(std::move(e));
  }
  return found;
}

std::vector<EntryPoint> find_entry_points(const std::string& export_dir,
                                          std::vector<Diagnostic>* diagnostics) {
  std::vector<EntryPoint> found;
  std::error_code ec;
  const ExportTexts files = read_export_texts(export_dir);
  for (const auto& [h, bytes] : files.headers) {
    if (is_helper_header(h.stem().string())) continue;
    const SourceText text(h.filename().string(), std::string(bytes));
    const Structure s = scan_structure(text);
    for (const Function& f : s.functions) {
      if (f.is_definition || f.name != h.stem().string()) continue;
      found.push_back(classify(f, h.filename().string(), text, files));
      break;
    }
  }
  if (found.empty()) {
    // No entry header: NAME.cu defining a non-static host function NAME.
    std::vector<fs::path> tus;
    for (const std::string& folder : source_folder_paths(export_dir, export_dir)) {
      for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && it->path().extension() == ".cu") tus.push_back(it->path());
      }
    }
    std::sort(tus.begin(), tus.end());
    for (const fs::path& cu : tus) {
      std::string bytes;
      if (!read_file(cu.string(), &bytes)) continue;
      const SourceText text(cu.filename().string(), std::move(bytes));
      const Structure s = scan_structure(text);
      for (const Function& f : s.functions) {
        if (!f.is_definition || f.is_static || f.kind != FunctionKind::Host ||
            f.name != cu.stem().string()) {
          continue;
        }
        EntryPoint e = classify(f, cu.filename().string(), text, files);
        e.prototype = std::string(text.bytes().substr(f.signature.begin, f.signature.end - f.signature.begin)) + ";";
        e.header.clear();
        for (const auto& h : files.headers) {
          if (ends_with(h.first.stem().string(), "_types")) e.type_headers.push_back(h.first.filename().string());
        }
        found.push_back(std::move(e));
        break;
      }
    }
  }
  if (found.empty()) found = find_model_entry_points(export_dir);
  // GPU Coder's project is named after its (first) entry point: PROJECT_initialize.h.
  const std::string project = project_name(export_dir);
  const bool has_project = std::any_of(found.begin(), found.end(),
                                       [&](const EntryPoint& e) { return e.name == project; });
  // Other functions with headers are internal, unless the export names them entry points too.
  const std::set<std::string> named = named_entry_points(files);
  for (EntryPoint& e : found) e.internal = has_project && e.name != project && named.count(e.name) == 0;
  if (found.empty() && diagnostics != nullptr) {
    diagnostics->push_back({codes::k_verify_no_entry, Severity::Error, export_dir, 0, 0, "verify",
                            "no entry point found: no header NAME.h declaring a function NAME, nor a NAME.cu defining one, "
                            "nor a Simulink model's MODEL.h declaring MODEL_step(), MODEL_U and MODEL_Y", ""});
  }
  std::sort(found.begin(), found.end(),
            [](const EntryPoint& a, const EntryPoint& b) { return a.name < b.name; });
  return found;
}

}  // namespace gc2cl
