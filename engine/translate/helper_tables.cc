#include "translate/helper_tables.h"

#include <algorithm>

#include "translate/code_search.h"
#include "translate/type_map.h"

namespace gc2cl {

HelperTables find_helper_tables(const std::string& code, const Structure& structure,
                                const std::vector<int>& runtime_tables,
                                const std::set<int>& writable,
                                const std::vector<int>& helper_defs,
                                const std::map<int, std::set<std::string>>& uses) {
  std::map<std::string, std::set<int>> direct;
  for (int hi : helper_defs) {
    const Function& f = structure.functions[static_cast<std::size_t>(hi)];
    for (int gi : runtime_tables)
      if (!find_identifier(code, f.body, structure.globals[static_cast<std::size_t>(gi)].name).empty())
        direct[f.name].insert(gi);
  }
  HelperTables out;
  out.writable = writable;
  for (int hi : helper_defs) {
    const Function& f = structure.functions[static_cast<std::size_t>(hi)];
    std::set<int> all = direct[f.name];
    auto it = uses.find(hi);
    if (it != uses.end())
      for (const std::string& h : it->second) all.insert(direct[h].begin(), direct[h].end());
    if (all.empty()) continue;
    std::vector<int>& v = out.needed[f.name];
    for (int gi : all)
      if (std::find(v.begin(), v.end(), gi) == v.end()) v.push_back(gi);
    std::sort(v.begin(), v.end());
  }
  return out;
}

std::string HelperTables::extra_params(const Structure& structure, const std::string& helper) const {
  auto it = needed.find(helper);
  if (it == needed.end()) return "";
  std::string s;
  for (int gi : it->second) {
    const GlobalVar& g = structure.globals[static_cast<std::size_t>(gi)];
    s += std::string(writable.count(gi) != 0 ? ", __global " : ", __constant ") +
         cl_boundary_type(g.type) + " *" + g.name;
  }
  return s;
}

std::vector<std::pair<std::size_t, std::string>> HelperTables::call_args(
    const std::string& code, const Structure& structure, Span within) const {
  std::vector<std::pair<std::size_t, std::string>> out;
  for (const auto& [helper, tables] : needed) {
    std::string args;
    for (int gi : tables) args += ", " + structure.globals[static_cast<std::size_t>(gi)].name;
    for (std::size_t close : call_closing_parens(code, within, helper)) out.emplace_back(close, args);
  }
  return out;
}

std::vector<std::pair<Span, std::string>> HelperTables::scalar_symbol_edits(
    const std::string& code, const Structure& structure, Span within,
    const std::set<int>& symbols) const {
  std::vector<std::pair<Span, std::string>> out;
  std::set<std::string> done;  // a name declared twice (invalid CUDA) is rewritten once
  for (int gi : symbols) {
    const GlobalVar& g = structure.globals[static_cast<std::size_t>(gi)];
    if (g.is_array || !done.insert(g.name).second) continue;
    for (std::size_t hit : find_identifier(code, within, g.name)) {
      const std::size_t next = skip_space(code, hit + g.name.size());
      if (next < within.end && code[next] == '.' && (next + 1 >= code.size() || code[next + 1] != '.'))
        out.emplace_back(Span{hit, next + 1}, g.name + "->");
      else
        out.emplace_back(Span{hit, hit + g.name.size()}, "(*" + g.name + ")");
    }
  }
  return out;
}

}  // namespace gc2cl
