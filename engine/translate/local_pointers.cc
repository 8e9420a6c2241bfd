#include "translate/local_pointers.h"

#include <map>

#include "translate/code_search.h"

namespace gc2cl {
namespace {

bool is_qualified(const std::string& type) {
  for (const char* q : {"__global", "__local", "__constant", "__private"})
    if (type.find(q) != std::string::npos) return true;
  return false;
}

// The identifier an expression starts from once casts `(T *)`, '&', '*' and '(' are skipped; "" if
// it does not start with one.
std::string root_identifier(const std::string& code, std::size_t pos, std::size_t end) {
  while (pos < end) {
    pos = skip_space(code, pos);
    if (pos >= end) return "";
    if (code[pos] == '&' || code[pos] == '*') {
      ++pos;
      continue;
    }
    if (code[pos] == '(') {
      const std::size_t close = matching_bracket(code, pos, end);
      if (close == std::string::npos) return "";
      const std::string inner = code.substr(pos + 1, close - pos - 1);
      // A cast: the parenthesised text ends in '*'; anything else is a grouping parenthesis.
      const std::size_t last = inner.find_last_not_of(" \t\n");
      pos = last != std::string::npos && inner[last] == '*' ? close + 1 : pos + 1;
      continue;
    }
    std::size_t e = pos;
    while (e < end && is_ident_char(code[e])) ++e;
    return code.substr(pos, e - pos);
  }
  return "";
}

struct PointerLocal {
  std::size_t type_begin;  // where `__local ` goes
};

// `T *name;` declarations at statement starts inside `body` (T one or more identifiers).
std::map<std::string, PointerLocal> pointer_locals(const std::string& code, Span body) {
  std::map<std::string, PointerLocal> out;
  for (std::size_t i = body.begin; i < body.end; ++i) {
    if (code[i] != ';' && code[i] != '{' && code[i] != '}') continue;
    std::size_t p = skip_space(code, i + 1);
    const std::size_t type_begin = p;
    std::size_t words = 0;
    std::size_t q = p;
    while (q < body.end && is_ident_char(code[q])) {
      std::size_t e = q;
      while (e < body.end && is_ident_char(code[e])) ++e;
      ++words;
      q = skip_space(code, e);
    }
    if (words == 0 || q >= body.end || code[q] != '*') continue;
    const std::string type = code.substr(type_begin, q - type_begin);
    if (is_qualified(type) || type.compare(0, 6, "return") == 0) continue;
    std::size_t n = skip_space(code, q + 1);
    std::size_t e = n;
    while (e < body.end && is_ident_char(code[e])) ++e;
    if (e == n || skip_space(code, e) >= body.end || code[skip_space(code, e)] != ';') continue;
    out.emplace(code.substr(n, e - n), PointerLocal{type_begin});
  }
  return out;
}

}  // namespace

std::vector<LocalPointerEdit> local_pointer_edits(const std::string& code, Span body,
                                                  const std::set<std::string>& shared_arrays) {
  std::vector<LocalPointerEdit> edits;
  if (shared_arrays.empty()) return edits;
  const std::map<std::string, PointerLocal> locals = pointer_locals(code, body);
  std::set<std::string> into_local = shared_arrays;
  std::set<std::string> local_pointers;
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [name, decl] : locals) {
      if (into_local.count(name) != 0) continue;
      for (std::size_t hit : find_identifier(code, body, name)) {
        const std::size_t eq = skip_space(code, hit + name.size());
        if (eq + 1 >= body.end || code[eq] != '=' || code[eq + 1] == '=') continue;
        if (into_local.count(root_identifier(code, eq + 1, body.end)) == 0) continue;
        into_local.insert(name);
        local_pointers.insert(name);
        grew = true;
        break;
      }
    }
  }
  for (const std::string& name : local_pointers)
    edits.push_back(LocalPointerEdit{Span{locals.at(name).type_begin, locals.at(name).type_begin},
                                     "__local "});
  // Casts `(T *)` whose operand starts from a pointer into __shared__ memory.
  for (std::size_t i = body.begin; i < body.end; ++i) {
    if (code[i] != '(') continue;
    const std::size_t close = matching_bracket(code, i, body.end);
    if (close == std::string::npos) continue;
    const std::string inner = code.substr(i + 1, close - i - 1);
    const std::size_t last = inner.find_last_not_of(" \t\n");
    if (last == std::string::npos || inner[last] != '*' || is_qualified(inner)) continue;
    bool type_like = true;
    for (char c : inner.substr(0, last))
      if (!is_ident_char(c) && c != ' ' && c != '\t' && c != '\n' && c != '*') type_like = false;
    if (!type_like || !is_ident_char(inner[inner.find_first_not_of(" \t\n")])) continue;
    if (into_local.count(root_identifier(code, close + 1, body.end)) == 0) continue;
    edits.push_back(LocalPointerEdit{Span{i + 1, i + 1}, "__local "});
  }
  return edits;
}

}  // namespace gc2cl
