#include "translate/device_types.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <functional>

#include "translate/code_search.h"
#include "translate/type_map.h"

namespace gc2cl {
namespace {

// Built-in complex types of rtwtypes (gc2cl_device.h defines them for OpenCL).
int builtin_struct_size(const std::string& type) {
  if (type == "creal_T" || type == "creal64_T") return 16;
  if (type == "creal32_T") return 8;
  if (type == "cint32_T" || type == "cuint32_T") return 8;
  if (type == "cint16_T" || type == "cuint16_T") return 4;
  if (type == "cint8_T" || type == "cuint8_T") return 2;
  return 0;
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

}  // namespace

void collect_identifiers(const std::string& code, Span span, std::set<std::string>* out) {
  std::size_t i = span.begin;
  const std::size_t end = std::min(span.end, code.size());
  while (i < end) {
    if (is_ident_char(code[i]) && std::isdigit(static_cast<unsigned char>(code[i])) == 0) {
      std::size_t j = i;
      while (j < end && is_ident_char(code[j])) ++j;
      out->insert(code.substr(i, j - i));
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(code[i])) != 0) {
      while (i < end && is_ident_char(code[i])) ++i;
    } else {
      ++i;
    }
  }
}

DeviceTypes::DeviceTypes(const SourceText& tu, const Structure& structure,
                         const SplitOptions& options) {
  // Headers first (they come first in the TU), depth-first in include order.
  std::set<std::string> visited;
  std::size_t rank = 0;
  std::vector<std::pair<const SourceText*, std::string>> files;
  std::function<void(const SourceText&, const std::vector<Include>&, const std::string&)> walk;
  std::vector<Structure> header_structures;
  header_structures.reserve(options.headers.size() + 1);
  walk = [&](const SourceText& from, const std::vector<Include>& includes,
             const std::string& from_path) {
    (void)from;
    for (const Include& inc : includes) {
      if (inc.is_system || inc.target.empty()) continue;
      const std::string candidates[] = {directory_of(from_path) + inc.target, inc.target};
      for (const std::string& candidate : candidates) {
        auto it = std::find_if(options.headers.begin(), options.headers.end(),
                               [&](const HeaderSource& h) { return h.relative_path == candidate; });
        if (it == options.headers.end() || it->text == nullptr) continue;
        if (!visited.insert(candidate).second) break;
        header_structures.push_back(scan_structure(*it->text));
        const Structure& hs = header_structures.back();
        walk(*it->text, hs.includes, candidate);
        add_file(*it->text, hs, false, candidate, ++rank);
        break;
      }
    }
  };
  walk(tu, structure.includes, options.relative_path);
  add_file(tu, structure, true, options.relative_path, ++rank);
}

void DeviceTypes::add(TypeDefinition def) {
  if (def.name.empty() || m_types.count(def.name) != 0) return;
  m_order.push_back(def.name);
  m_types[def.name] = std::move(def);
}

void DeviceTypes::add_file(const SourceText& text, const Structure& structure, bool from_tu,
                           const std::string& origin, std::size_t file_rank) {
  const std::string& code = text.code_view();
  for (const TypeBlock& block : structure.types) {
    if (block.name.empty() || m_types.count(block.name) != 0) continue;
    const std::string block_code = code.substr(block.decl.begin, block.decl.size());
    const std::size_t open = block_code.find('{');
    const std::size_t close = block_code.rfind('}');
    if (open == std::string::npos || close == std::string::npos || close < open) continue;
    TypeDefinition def;
    def.name = block.name;
    def.text = text.bytes().substr(block.decl.begin, block.decl.size());
    const std::string head = normalise_space(block_code.substr(0, open));
    if (head.compare(0, 7, "typedef") != 0 && head.compare(0, 6, "struct") == 0)
      def.text += "\ntypedef struct " + block.name + " " + block.name + ";";
    def.body_code = block_code.substr(open + 1, close - open - 1);
    def.from_tu = from_tu;
    def.tu_span = block.decl;
    def.origin = origin;
    def.order = file_rank * 100000000 + block.decl.begin;
    add(std::move(def));
  }
  // gc2cl_device.h is OpenCL C's rtwtypes: the export's scalar typedefs and limits would clash.
  const std::string base = origin.substr(origin.rfind('/') == std::string::npos ? 0 : origin.rfind('/') + 1);
  if (base == "rtwtypes.h" || base == "tmwtypes.h") return;
  add_aliases(text, structure, from_tu, origin, file_rank);
  add_macros(text, structure, from_tu, origin, file_rank);
}

namespace {
bool inside_any_body(const Structure& structure, std::size_t pos) {
  for (const Function& f : structure.functions)
    if (f.is_definition && f.body.begin <= pos && pos < f.body.end) return true;
  return false;
}

bool inside_any_block(const Structure& structure, std::size_t pos) {
  for (const TypeBlock& b : structure.types)
    if (b.decl.begin <= pos && pos < b.decl.end) return true;
  return inside_any_body(structure, pos);
}
}  // namespace

// `typedef OLD NEW;` (GPU Coder's `typedef struct X_tag X;` forward declarations and its
// `typedef sHASH struct_T;` renames): no braces, no function-pointer parentheses.
void DeviceTypes::add_aliases(const SourceText& text, const Structure& structure, bool from_tu,
                              const std::string& origin, std::size_t file_rank) {
  const std::string& code = text.code_view();
  for (std::size_t at = code.find("typedef"); at != std::string::npos;
       at = code.find("typedef", at + 7)) {
    if ((at > 0 && is_ident_char(code[at - 1])) ||
        (at + 7 < code.size() && is_ident_char(code[at + 7])))
      continue;
    const std::size_t semi = code.find(';', at);
    if (semi == std::string::npos) break;
    const std::string stmt = code.substr(at + 7, semi - at - 7);
    if (stmt.find_first_of("{}()") != std::string::npos || inside_any_block(structure, at))
      continue;
    std::string decl = stmt;
    const std::size_t bracket = decl.find('[');
    if (bracket != std::string::npos) decl = decl.substr(0, bracket);
    std::size_t e = decl.find_last_not_of(" \t\r\n");
    if (e == std::string::npos || !is_ident_char(decl[e])) continue;
    std::size_t b = e;
    while (b > 0 && is_ident_char(decl[b - 1])) --b;
    TypeDefinition def;
    def.kind = TypeDefinition::Kind::Alias;
    def.name = decl.substr(b, e + 1 - b);
    std::string old = normalise_space(decl.substr(0, b));
    for (const char* lead : {"const ", "struct ", "union ", "enum "})
      if (old.compare(0, std::string(lead).size(), lead) == 0) old = old.substr(std::string(lead).size());
    if (old.empty() || old == def.name || classify_scalar(def.name).bytes > 0) continue;
    def.aliased = old;
    def.body_code = stmt.substr(0, b) + (bracket != std::string::npos ? stmt.substr(bracket) : "");
    def.text = text.bytes().substr(at, semi + 1 - at);
    def.from_tu = from_tu;
    def.tu_span = Span{at, semi + 1};
    def.origin = origin;
    def.order = file_rank * 100000000 + at;
    add(std::move(def));
  }
}

// File-scope `#define NAME ...` and `#define NAME(args) ...` (rt_defines.h's RT_PI, a chart
// header's sizes, the TU's own constants); continuation lines included.
void DeviceTypes::add_macros(const SourceText& text, const Structure& structure, bool from_tu,
                             const std::string& origin, std::size_t file_rank) {
  const std::string& bytes = text.bytes();
  const std::string& pp = text.code_and_preprocessor_view();
  for (std::size_t pos = 0; pos < bytes.size();) {
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) eol = bytes.size();
    std::size_t p = pos;
    while (p < eol && (bytes[p] == ' ' || bytes[p] == '\t')) ++p;
    if (!(p < eol && text.kind(p) == ByteKind::Preprocessor && bytes[p] == '#')) {
      pos = eol + 1;
      continue;
    }
    std::size_t end = eol;  // continuation lines
    while (end < bytes.size() && text.kind(end) == ByteKind::Preprocessor) {
      const std::size_t next = bytes.find('\n', end + 1);
      end = next == std::string::npos ? bytes.size() : next;
    }
    const std::size_t d = skip_space(pp, p + 1);
    if (pp.compare(d, 6, "define") == 0 && d + 6 < pp.size() && !is_ident_char(pp[d + 6]) &&
        !inside_any_body(structure, p)) {
      const std::size_t n = skip_space(pp, d + 6);
      std::size_t ne = n;
      while (ne < end && is_ident_char(pp[ne])) ++ne;
      TypeDefinition def;
      def.kind = TypeDefinition::Kind::Macro;
      def.name = pp.substr(n, ne - n);
      std::size_t value = ne;
      if (value < end && pp[value] == '(') {
        const std::size_t close = pp.find(')', value);
        value = close == std::string::npos || close > end ? end : close + 1;
      }
      def.body_code = pp.substr(value, end - value);
      std::string t = bytes.substr(pos, end - pos);
      if (!t.empty() && t.back() == '\r') t.pop_back();
      def.text = t;
      def.from_tu = from_tu;
      def.tu_span = Span{pos, end};
      def.origin = origin;
      def.order = file_rank * 100000000 + pos;
      if (!def.name.empty() && def.name.compare(0, 2, "__") != 0) add(std::move(def));
    }
    pos = end < bytes.size() ? end + 1 : end;
  }
}

std::string DeviceTypes::resolve(const std::string& type) const {
  std::string t = type;
  for (int hops = 0; hops < 16; ++hops) {
    auto it = m_types.find(t);
    if (it == m_types.end() || it->second.kind != TypeDefinition::Kind::Alias) return t;
    t = it->second.aliased;
  }
  return t;
}

bool DeviceTypes::is_known_struct(const std::string& alias) const {
  const std::string type = resolve(alias);
  auto it = m_types.find(type);
  return (it != m_types.end() && it->second.kind == TypeDefinition::Kind::Block) ||
         builtin_struct_size(type) > 0;
}

bool DeviceTypes::struct_has_pointers(const std::string& alias) const {
  const std::string type = resolve(alias);
  auto it = m_types.find(type);
  if (it == m_types.end() || it->second.kind != TypeDefinition::Kind::Block) return false;
  if (it->second.body_code.find('*') != std::string::npos) return true;
  // A member of another struct type that holds pointers.
  std::set<std::string> ids;
  collect_identifiers(it->second.body_code, Span{0, it->second.body_code.size()}, &ids);
  for (const std::string& id : ids)
    if (id != type && m_types.count(id) != 0 && struct_has_pointers(id)) return true;
  return false;
}

bool DeviceTypes::struct_has_bool(const std::string& alias) const {
  const std::string type = resolve(alias);
  auto it = m_types.find(type);
  if (it == m_types.end() || it->second.kind != TypeDefinition::Kind::Block) return false;
  std::set<std::string> ids;
  collect_identifiers(it->second.body_code, Span{0, it->second.body_code.size()}, &ids);
  for (const std::string& id : ids) {
    if (id == "bool" || id == "boolean_T" || (resolve(id) == "bool")) return true;
    if (id != type && m_types.count(id) != 0 && struct_has_bool(id)) return true;
  }
  return false;
}

int DeviceTypes::struct_size(const std::string& alias) const {
  const std::string type = resolve(alias);
  const int builtin = builtin_struct_size(type);
  if (builtin > 0) return builtin;
  auto it = m_types.find(type);
  if (it == m_types.end() || it->second.kind != TypeDefinition::Kind::Block) return 0;
  // Members `T a;` or `T a[N];` of known scalars or structs, natural alignment.
  int offset = 0;
  int align = 1;
  const std::string& body = it->second.body_code;
  std::size_t start = 0;
  while (start < body.size()) {
    std::size_t semi = body.find(';', start);
    if (semi == std::string::npos) break;
    std::string member = normalise_space(body.substr(start, semi - start));
    start = semi + 1;
    if (member.empty()) continue;
    int count = 1;
    const std::size_t bracket = member.find('[');
    if (bracket != std::string::npos) {
      count = std::atoi(member.c_str() + bracket + 1);
      if (count <= 0) return 0;
      member = normalise_space(member.substr(0, bracket));
    }
    const std::size_t space = member.rfind(' ');
    if (space == std::string::npos) return 0;
    const std::string member_type = member.substr(0, space);
    int size = classify_scalar(resolve(member_type)).bytes;
    int member_align = size;
    if (size == 0) {
      size = struct_size(member_type);
      if (size == 0) return 0;
      member_align = std::min(size, 8);
    }
    offset = (offset + member_align - 1) / member_align * member_align + size * count;
    align = std::max(align, member_align);
  }
  return offset == 0 ? 0 : (offset + align - 1) / align * align;
}

std::string DeviceTypes::emx_data_type(const std::string& alias) const {
  auto it = m_types.find(resolve(alias));
  if (it == m_types.end() || it->second.kind != TypeDefinition::Kind::Block) return "";
  // Members one by one: `T *data;` and `int32_T *size;` (or `int *size;`) make it an emxArray.
  std::string data_type;
  bool has_size = false;
  const std::string& body = it->second.body_code;
  for (std::size_t start = 0, semi; (semi = body.find(';', start)) != std::string::npos; start = semi + 1) {
    const std::string member = normalise_space(body.substr(start, semi - start));
    const std::size_t star = member.rfind('*');
    if (star == std::string::npos || member.find('*') != star) continue;
    const std::string name = normalise_space(member.substr(star + 1));
    std::string type = normalise_space(member.substr(0, star));
    if (type.compare(0, 6, "const ") == 0) type = type.substr(6);
    if (name == "data") data_type = type;
    if (name == "size") has_size = classify_scalar(resolve(type)).cls == ScalarClass::Integer;
  }
  return has_size ? data_type : "";
}

// rtwtypes' struct types that helper_runtime/device/gc2cl_device.h defines for every .cl: emitting
// the export's copy (from its rtwtypes.h) again would be a redefinition.
static bool defined_by_device_header(const std::string& name) {
  static const std::set<std::string> k_names = {"creal32_T", "creal_T",  "creal64_T", "cint8_T",  "cuint8_T",
                                                "cint16_T",  "cuint16_T", "cint32_T",  "cuint32_T"};
  return k_names.count(name) != 0;
}

std::vector<const TypeDefinition*> DeviceTypes::needed(
    const std::set<std::string>& identifiers) const {
  std::set<std::string> wanted;
  std::vector<std::string> stack;
  for (const std::string& id : identifiers)
    if (m_types.count(id) != 0 && !(defined_by_device_header(id) && !m_types.at(id).from_tu)) stack.push_back(id);
  while (!stack.empty()) {
    const std::string name = stack.back();
    stack.pop_back();
    if (!wanted.insert(name).second) continue;
    std::set<std::string> ids;
    const std::string& body = m_types.at(name).body_code;
    collect_identifiers(body, Span{0, body.size()}, &ids);
    for (const std::string& id : ids)
      if (m_types.count(id) != 0 && wanted.count(id) == 0 &&
          !(defined_by_device_header(id) && !m_types.at(id).from_tu))
        stack.push_back(id);
  }
  std::vector<const TypeDefinition*> out;
  for (const std::string& name : m_order)
    if (wanted.count(name) != 0) out.push_back(&m_types.at(name));
  std::stable_sort(out.begin(), out.end(), [](const TypeDefinition* a, const TypeDefinition* b) {
    return a->order < b->order;
  });
  return out;
}

}  // namespace gc2cl
