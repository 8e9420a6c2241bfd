#include "translate/external_helpers.h"

#include <map>

#include "translate/code_search.h"

namespace gc2cl {

std::string device_helper_signature(const Function& f, const std::string& bytes, bool overloaded,
                                    const std::vector<std::string>* spaces,
                                    const std::string& name) {
  std::string s;
  if (overloaded) s += "__attribute__((overloadable)) ";
  s += f.return_type + " " + (name.empty() ? f.name : name) + "(";
  if (f.params.empty()) s += "void";
  for (std::size_t i = 0; i < f.params.size(); ++i) {
    const Param& p = f.params[i];
    if (i) s += ", ";
    if (p.pointer_depth == 1 || p.is_array) {
      // Device helpers get global pointers: GPU Coder passes them kernel buffers. A clone takes
      // the address spaces its calls pass (address_space_clones.h).
      const bool given = spaces != nullptr && i < spaces->size() && !(*spaces)[i].empty();
      s += (given ? (*spaces)[i] : std::string("__global")) + " " +
           std::string(p.is_const ? "const " : "") + p.type + " *" + p.name;
    } else {
      s += normalise_space(bytes.substr(p.span.begin, p.span.size()));
    }
  }
  return s + ")";
}

ExternalHelpers find_external_helpers(
    const std::vector<std::pair<std::string, std::shared_ptr<const SourceText>>>& tus) {
  ExternalHelpers out;
  std::map<std::string, int> definitions;
  for (const auto& [path, src] : tus) {
    // Cheap test first: most TUs have only static helpers (GPU Coder's default).
    const std::string& code = src->code_view();
    bool candidate = false;
    for (std::size_t hit : find_identifier(code, Span{0, code.size()}, "__device__")) {
      std::size_t line = code.rfind('\n', hit);
      line = line == std::string::npos ? 0 : line + 1;
      if (code.substr(line, hit - line).find("static") == std::string::npos) candidate = true;
    }
    if (!candidate) continue;
    const Structure st = scan_structure(*src);
    for (const Function& f : st.functions) {
      if (!f.is_definition || f.is_static ||
          (f.kind != FunctionKind::Device && f.kind != FunctionKind::HostDevice))
        continue;
      ExternalHelper h;
      h.name = f.name;
      h.file = path;
      h.line = src->line_col(f.decl.begin).line;
      h.signature = device_helper_signature(f, src->bytes(), false);
      h.body = src->bytes().substr(f.body.begin, f.body.size());
      for (const Function& g : st.functions)
        if (g.is_definition && !g.is_static && g.name != f.name &&
            calls_function(code, f.body, g.name))
          h.calls.insert(g.name);
      ++definitions[h.name];
      out.helpers.push_back(std::move(h));
    }
  }
  for (ExternalHelper& h : out.helpers)
    if (definitions[h.name] > 1) h.signature = "__attribute__((overloadable)) " + h.signature;
  return out;
}

std::vector<const ExternalHelper*> ExternalHelpers::needed_by(
    const std::string& code, const std::set<std::string>& defined) const {
  std::set<std::string> names;
  std::vector<std::string> stack;
  for (const ExternalHelper& h : helpers)
    if (defined.count(h.name) == 0 && calls_function(code, Span{0, code.size()}, h.name))
      stack.push_back(h.name);
  while (!stack.empty()) {
    const std::string n = stack.back();
    stack.pop_back();
    if (!names.insert(n).second) continue;
    for (const ExternalHelper& h : helpers)
      if (h.name == n)
        for (const std::string& c : h.calls)
          if (defined.count(c) == 0) stack.push_back(c);
  }
  std::vector<const ExternalHelper*> out;
  for (const ExternalHelper& h : helpers)
    if (names.count(h.name) != 0) out.push_back(&h);
  return out;
}

}  // namespace gc2cl
