#include "translate/half_storage.h"

#include "translate/code_search.h"

namespace gc2cl {
namespace {

// The ';' ending the expression statement that holds `pos`, outside brackets.
std::size_t statement_end(const std::string& code, std::size_t pos, std::size_t end) {
  int depth = 0;
  for (std::size_t i = pos; i < end; ++i) {
    const char ch = code[i];
    if (ch == '(' || ch == '[' || ch == '{') ++depth;
    if (ch == ')' || ch == ']' || ch == '}') {
      if (depth == 0) return std::string::npos;
      --depth;
    }
    if (ch == ';' && depth == 0) return i;
  }
  return std::string::npos;
}

// True when `pos` starts a statement: after ; { } or the ')' of an if/for/while head, or `else`.
bool starts_statement(const std::string& code, std::size_t body_begin, std::size_t pos) {
  std::size_t p = pos;
  while (p > body_begin && (code[p - 1] == ' ' || code[p - 1] == '\t' || code[p - 1] == '\n' ||
                            code[p - 1] == '\r'))
    --p;
  if (p <= body_begin) return true;
  const char prev = code[p - 1];
  if (prev == ';' || prev == '{' || prev == '}' || prev == ')') return true;
  return p >= body_begin + 4 && code.compare(p - 4, 4, "else") == 0 &&
         (p - 4 == body_begin || !is_ident_char(code[p - 5]));
}

// '=' (not '==') at `pos` after spaces: the offset of '=', npos otherwise; `*compound` is set for
// += -= *= /= ... and ++ / --.
std::size_t assignment_at(const std::string& code, std::size_t pos, bool* compound) {
  const std::size_t p = skip_space(code, pos);
  *compound = false;
  if (p + 1 >= code.size()) return std::string::npos;
  if (code[p] == '=' && code[p + 1] != '=') return p;
  const std::string two = code.substr(p, 2);
  if (two == "++" || two == "--") *compound = true;
  if (code[p + 1] == '=' && std::string("+-*/%&|^").find(code[p]) != std::string::npos)
    *compound = true;
  if ((two == "<<" || two == ">>") && p + 2 < code.size() && code[p + 2] == '=') *compound = true;
  return std::string::npos;
}

}  // namespace

HalfRewrite rewrite_half_storage(const std::string& code, Span body,
                                 const std::vector<std::string>& buffers,
                                 const std::vector<std::string>& emx_buffers) {
  HalfRewrite out;
  std::vector<HalfEdit> roundings, reads, stores, locals;
  auto fail = [&](const std::string& why) {
    if (out.unsupported.empty()) out.unsupported = why;
  };
  auto subscripts = [&](const std::string& name, bool emx) {
    for (std::size_t hit : find_identifier(code, body, name)) {
      std::size_t p = skip_space(code, hit + name.size());
      if (emx) {
        // NAME.data[i]; the split has checked that .data is the only member used.
        if (p >= body.end || code[p] != '.') continue;
        p = skip_space(code, p + 1);
        if (code.compare(p, 4, "data") != 0) continue;
        p = skip_space(code, p + 4);
      }
      if (p >= body.end || code[p] != '[') {
        fail("half precision buffer '" + name + "' is used other than by subscript");
        continue;
      }
      const std::size_t close = matching_bracket(code, p, body.end, '[', ']');
      if (close == std::string::npos) {
        fail("unbalanced subscript of half precision buffer '" + name + "'");
        continue;
      }
      bool compound = false;
      const std::size_t eq = assignment_at(code, close + 1, &compound);
      if (compound) {
        fail("compound assignment or increment of half precision buffer '" + name + "'");
        continue;
      }
      if (eq == std::string::npos) {
        reads.push_back({Span{hit, hit}, "vload_half(0, &"});
        reads.push_back({Span{close + 1, close + 1}, ")"});
        continue;
      }
      const std::size_t semi = statement_end(code, eq + 1, body.end);
      if (!starts_statement(code, body.begin, hit) || semi == std::string::npos) {
        fail("a store to half precision buffer '" + name + "' that is not a statement of its own");
        continue;
      }
      stores.push_back({Span{hit, hit}, "gc2cl_store_half(&"});
      stores.push_back({Span{close + 1, eq + 1}, ","});
      stores.push_back({Span{semi, semi}, ")"});
    }
  };
  for (const std::string& b : buffers) subscripts(b, false);
  for (const std::string& b : emx_buffers) subscripts(b, true);

  // static_cast<__half>(v): CUDA rounds to nearest even from the source type.
  for (std::size_t hit : find_identifier(code, body, "static_cast")) {
    std::size_t p = skip_space(code, hit + 11);
    if (p >= body.end || code[p] != '<') continue;
    p = skip_space(code, p + 1);
    if (code.compare(p, 6, "__half") != 0 || (p + 6 < code.size() && is_ident_char(code[p + 6])))
      continue;
    p = skip_space(code, p + 6);
    if (p < body.end && code[p] == '>') reads.push_back({Span{hit, p + 1}, "gc2cl_to_half"});
  }

  // __half locals: float values rounded to half at every assignment.
  for (std::size_t hit : find_identifier(code, body, "__half")) {
    if (!starts_statement(code, body.begin, hit)) continue;  // a cast; left to the rules
    std::size_t p = skip_space(code, hit + 6);
    std::size_t e = p;
    while (e < body.end && is_ident_char(code[e])) ++e;
    if (e == p) continue;
    const std::string name = code.substr(p, e - p);
    const std::size_t after = skip_space(code, e);
    if (after >= body.end || (code[after] != ';' && code[after] != '=')) {
      fail("half precision local '" + name + "' is declared in a form other than `__half NAME;`");
      continue;
    }
    locals.push_back({Span{hit, hit + 6}, "float"});
    for (std::size_t use : find_identifier(code, Span{hit + 6, body.end}, name)) {
      bool compound = false;
      const std::size_t eq = assignment_at(code, use + name.size(), &compound);
      if (compound) {
        fail("compound assignment or increment of half precision local '" + name + "'");
        continue;
      }
      if (eq == std::string::npos) continue;
      const std::size_t semi = statement_end(code, eq + 1, body.end);
      if (semi == std::string::npos) {
        fail("an assignment to half precision local '" + name + "' that is not a statement of its own");
        continue;
      }
      const std::size_t rhs = skip_space(code, eq + 1);
      roundings.push_back({Span{rhs, rhs}, "gc2cl_to_half("});
      locals.push_back({Span{semi, semi}, ")"});
    }
  }
  // Zero-length insertions at one offset are applied in this order: a rounding opens before a read
  // that starts its right-hand side, and a read's ')' closes before the store's or the rounding's
  // that ends at the same ';'.
  for (auto* group : {&roundings, &reads, &stores, &locals})
    out.edits.insert(out.edits.end(), group->begin(), group->end());
  return out;
}

}  // namespace gc2cl
