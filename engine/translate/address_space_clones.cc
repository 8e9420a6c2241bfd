#include "translate/address_space_clones.h"

#include <re2/re2.h>

#include <cctype>

#include "translate/code_search.h"

namespace gc2cl {
namespace {

bool is_pointer(const Param& p) { return p.pointer_depth == 1 || p.is_array; }

char letter(const std::string& space) {
  if (space == "__local") return 'l';
  if (space == "__private") return 'p';
  if (space == "__constant") return 'c';
  return 'g';
}

// The variable an argument points into: `&tile[k]`, `(real_T *)&s`, `x + 3`, `*p` -> tile, s, x, p.
std::string base_identifier(std::string text) {
  static const RE2 cast(R"(^\(\s*(?:const\s+)?[A-Za-z_][\w ]*\*+\s*\))");
  for (;;) {
    const std::size_t p = text.find_first_not_of(" \t\n");
    if (p == std::string::npos) return "";
    text.erase(0, p);
    re2::StringPiece rest(text);
    if (RE2::Consume(&rest, cast)) {
      text = std::string(rest);
      continue;
    }
    if (text[0] == '&' || text[0] == '*' || text[0] == '(') {
      text.erase(0, 1);
      continue;
    }
    break;
  }
  std::size_t e = 0;
  while (e < text.size() && is_ident_char(text[e])) ++e;
  return e > 0 && !std::isdigit(static_cast<unsigned char>(text[0])) ? text.substr(0, e) : "";
}

std::set<std::string> shared_names(const std::string& code, Span body) {
  std::set<std::string> names;
  for (std::size_t hit : find_identifier(code, body, "__shared__")) {
    const std::size_t semi = code.find(';', hit);
    if (semi == std::string::npos || semi >= body.end) continue;
    std::string head = code.substr(hit, semi - hit);
    head = head.substr(0, head.find('['));
    const std::size_t e = head.find_last_not_of(" \t\n");
    if (e == std::string::npos) continue;
    std::size_t b = e;
    while (b > 0 && is_ident_char(head[b - 1])) --b;
    names.insert(head.substr(b, e - b + 1));
  }
  return names;
}

}  // namespace

AddressSpaceClones::AddressSpaceClones(const std::string& code_view, const Structure& structure,
                                       const std::vector<int>& kernels,
                                       const std::vector<int>& helpers,
                                       const std::set<std::string>& overloaded)
    : m_code(code_view), m_st(structure), m_overloaded(overloaded) {
  for (const Function& f : m_st.functions) m_taken.insert(f.name);
  for (int hi : helpers) {
    const Function& f = m_st.functions[static_cast<std::size_t>(hi)];
    if (overloaded.count(f.name) == 0) m_by_name[f.name] = hi;
  }
  for (int ki : kernels) {
    std::string problem;
    walk(Context{ki, {}, true}, &m_kernel[ki], &problem);
    if (!problem.empty()) m_kernel_problems[ki] = problem;
  }
  for (int hi : helpers) {
    const Function& f = m_st.functions[static_cast<std::size_t>(hi)];
    std::vector<std::string> spaces;
    for (const Param& p : f.params) spaces.push_back(is_pointer(p) ? "__global" : "");
    std::string unused;
    walk(Context{hi, spaces, false}, &m_helper[hi], &unused);
  }
  // Clones found while walking a clone are walked in turn (m_clones grows in the loop).
  for (std::size_t i = 0; i < m_clones.size(); ++i) {
    std::vector<CallRename> renames;
    std::string unused;
    const Context c{m_clones[i].function, m_clones[i].spaces, false};
    walk(c, &renames, &unused);
    m_clone_renames[i] = renames;
  }
}

std::string AddressSpaceClones::space_of(const Context& context, const std::string& argument,
                                         std::size_t call_at) const {
  const std::string id = base_identifier(argument);
  if (id.empty()) return "__global";
  const Function& f = m_st.functions[static_cast<std::size_t>(context.function)];
  for (std::size_t j = 0; j < f.params.size(); ++j) {
    if (f.params[j].name != id) continue;
    if (context.is_kernel) return is_pointer(f.params[j]) ? "__global" : "__private";
    return context.spaces[j].empty() ? "__private" : context.spaces[j];
  }
  if (context.is_kernel && shared_names(m_code, f.body).count(id) != 0) return "__local";
  for (const GlobalVar& g : m_st.globals)
    if (g.name == id) return g.qualifier == "__constant__" ? "__constant" : "__global";
  const std::vector<std::size_t> uses = find_identifier(m_code, Span{f.body.begin, call_at}, id);
  if (uses.empty()) return "__global";  // a macro or something gc2cl does not know: as before
  // A local pointer (`T *p = ...`) points to kernel buffers in GPU Coder's code; a local array or
  // scalar is the work-item's own memory.
  std::size_t b = uses.front();
  while (b > f.body.begin && (m_code[b - 1] == ' ' || m_code[b - 1] == '\t')) --b;
  return b > f.body.begin && m_code[b - 1] == '*' ? "__global" : "__private";
}

void AddressSpaceClones::walk(const Context& context, std::vector<CallRename>* renames,
                              std::string* problem) {
  const Function& f = m_st.functions[static_cast<std::size_t>(context.function)];
  auto calls = [&](const std::string& name, auto&& on_call) {
    for (std::size_t hit : find_identifier(m_code, f.body, name)) {
      const std::size_t open = skip_space(m_code, hit + name.size());
      if (open >= f.body.end || m_code[open] != '(') continue;
      const std::size_t close = matching_bracket(m_code, open, f.body.end);
      if (close == std::string::npos) continue;
      std::vector<std::string> args;
      for (const Span& s : split_top_level(m_code, Span{open + 1, close}))
        args.push_back(m_code.substr(s.begin, s.size()));
      on_call(hit, args);
    }
  };
  for (const auto& entry : m_by_name) {
    // Named copies: lambdas cannot capture structured bindings before C++20.
    const std::string& name = entry.first;
    const int target = entry.second;
    const Function& t = m_st.functions[static_cast<std::size_t>(target)];
    calls(name, [&](std::size_t hit, const std::vector<std::string>& args) {
      if (args.size() != t.params.size()) return;
      std::vector<std::string> spaces;
      std::string letters;
      bool all_global = true;
      for (std::size_t i = 0; i < args.size(); ++i) {
        spaces.push_back(is_pointer(t.params[i]) ? space_of(context, args[i], hit) : "");
        if (spaces.back().empty()) continue;
        letters += letter(spaces.back());
        all_global = all_global && spaces.back() == "__global";
      }
      if (all_global) return;
      std::string key = std::to_string(target) + ":" + letters;
      auto it = m_by_key.find(key);
      if (it == m_by_key.end()) {
        std::string clone = name + "_as_" + letters;
        for (int n = 2; m_taken.count(clone) != 0; ++n) clone = name + "_as_" + letters + std::to_string(n);
        m_taken.insert(clone);
        it = m_by_key.emplace(key, m_clones.size()).first;
        m_clones.push_back(HelperClone{target, clone, spaces});
        m_clone_renames.emplace_back();
      }
      renames->push_back(CallRename{hit, name.size(), m_clones[it->second].name});
    });
  }
  for (const std::string& name : m_overloaded) {
    calls(name, [&](std::size_t hit, const std::vector<std::string>& args) {
      for (const Function& t : m_st.functions) {
        if (t.name != name || !t.is_definition || t.params.size() != args.size()) continue;
        for (std::size_t i = 0; i < args.size(); ++i)
          if (is_pointer(t.params[i]) && space_of(context, args[i], hit) != "__global" &&
              problem->empty())
            *problem = "calls the overloaded helper '" + name + "' with a pointer to " +
                       space_of(context, args[i], hit) +
                       " memory; overloaded helpers are not cloned per address space";
      }
    });
  }
}

std::string AddressSpaceClones::kernel_problem(int kernel) const {
  auto it = m_kernel_problems.find(kernel);
  return it == m_kernel_problems.end() ? "" : it->second;
}

const std::vector<CallRename>& AddressSpaceClones::lookup(
    const std::map<int, std::vector<CallRename>>& m, int k) {
  static const std::vector<CallRename> none;
  auto it = m.find(k);
  return it == m.end() ? none : it->second;
}

}  // namespace gc2cl
