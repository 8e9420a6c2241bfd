// Structure scan: tokens over code_view(), one bracket-matching pass with an explicit stack (no
// recursion, so hostile nesting cannot overflow), then a file-scope walk for declarations and a
// linear walk for launches.
#include "structure.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <string_view>
#include <unordered_set>

namespace gc2cl {

namespace {

enum class Tok : std::uint8_t { Ident, Number, String, Char, Punct };

struct Token {
  std::uint32_t begin;
  std::uint32_t end;
  std::int32_t match;  // index of the partner bracket, -1 when none (or not a bracket)
  Tok kind;
};

constexpr std::size_t k_max_problems = 50;

bool is_ident_start(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '$';
}
bool is_ident_char(unsigned char c) { return is_ident_start(c) || (c >= '0' && c <= '9'); }
bool is_space(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

class Scanner {
 public:
  explicit Scanner(const SourceText& source)
      : m_source(source), m_code(source.code_view()), m_out() {}

  Structure run() {
    if (m_code.size() > 0x7FFFFFF0u) {
      problem("GC2CL-E106", 0, "file too large to scan (over 2 GiB)", "");
      return std::move(m_out);
    }
    if (m_source.has_unterminated_literal()) {
      std::size_t off = m_source.unterminated_offset();
      ByteKind k = m_source.kind(off);
      const char* what = k == ByteKind::BlockComment ? "block comment"
                         : k == ByteKind::Char        ? "character literal"
                                                      : "string literal";
      problem("GC2CL-E104", off, std::string("unterminated ") + what,
              "everything after it is treated as part of it");
    }
    tokenize();
    match_brackets();
    scan_includes();
    scan_file_scope();
    scan_launches();
    return std::move(m_out);
  }

 private:
  // ---- helpers -------------------------------------------------------------------------------
  std::string text(std::size_t t) const {
    return m_code.substr(m_tok[t].begin, m_tok[t].end - m_tok[t].begin);
  }
  bool is(std::size_t t, const char* s) const {
    std::size_t len = std::strlen(s);
    return m_tok[t].end - m_tok[t].begin == len && m_code.compare(m_tok[t].begin, len, s) == 0;
  }
  bool punct(std::size_t t, char c) const {
    return m_tok[t].kind == Tok::Punct && m_tok[t].end - m_tok[t].begin == 1 &&
           m_code[m_tok[t].begin] == c;
  }
  std::string where(std::size_t offset) const {
    LineCol lc = m_source.line_col(offset);
    return std::to_string(lc.line) + ":" + std::to_string(lc.col);
  }

  // False once the cap is reached, so callers can skip building messages nobody will read.
  bool can_report() const { return m_out.problems.size() <= k_max_problems; }

  void problem(const std::string& code, std::size_t offset, const std::string& message,
               const std::string& hint) {
    if (m_out.problems.size() > k_max_problems) return;
    Diagnostic d;
    d.code = code;
    d.severity = Severity::Error;
    d.file = m_source.path();
    LineCol lc = m_source.line_col(offset);
    d.line = lc.line;
    d.col = lc.col;
    d.rule = "engine/scan";
    if (m_out.problems.size() == k_max_problems) {
      d.code = "GC2CL-E100";
      d.message = "too many scan problems; the rest are not reported";
    } else {
      d.message = message;
      d.hint = hint;
    }
    m_out.problems.push_back(std::move(d));
  }

  // ---- pass 1: tokens ------------------------------------------------------------------------
  void tokenize() {
    const std::string& c = m_code;
    const std::size_t n = c.size();
    m_tok.reserve(n / 2 + 16);  // generous: reserved pages that are never written cost nothing
    std::size_t i = 0;
    if (n >= 3 && c.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;  // a UTF-8 BOM is not a token
    while (i < n) {
      unsigned char ch = static_cast<unsigned char>(c[i]);
      ByteKind k = m_source.kind(i);
      if (k == ByteKind::String || k == ByteKind::Char) {
        std::size_t j = i + 1;
        while (j < n && m_source.kind(j) == k) ++j;
        push(i, j, k == ByteKind::String ? Tok::String : Tok::Char);
        i = j;
        continue;
      }
      if (is_space(ch)) {
        ++i;
        continue;
      }
      if (is_ident_start(ch)) {
        std::size_t j = i + 1;
        while (j < n && is_ident_char(static_cast<unsigned char>(c[j]))) ++j;
        push(i, j, Tok::Ident);
        i = j;
        continue;
      }
      if ((ch >= '0' && ch <= '9') ||
          (ch == '.' && i + 1 < n && c[i + 1] >= '0' && c[i + 1] <= '9')) {
        std::size_t j = i + 1;
        while (j < n) {
          unsigned char d = static_cast<unsigned char>(c[j]);
          if (is_ident_char(d) || d == '.' || d == '\'') {
            ++j;
          } else if ((d == '+' || d == '-') &&
                     (c[j - 1] == 'e' || c[j - 1] == 'E' || c[j - 1] == 'p' || c[j - 1] == 'P')) {
            ++j;
          } else {
            break;
          }
        }
        push(i, j, Tok::Number);
        i = j;
        continue;
      }
      // Punctuation: the few multi-byte tokens the scan needs to tell apart.
      std::size_t len = 1;
      if ((ch == '<' || ch == '>') && i + 2 < n && c[i + 1] == c[i] && c[i + 2] == c[i]) {
        len = 3;  // <<< and >>>
      } else if ((ch == '<' || ch == '>' || ch == ':' || ch == '&') && i + 1 < n &&
                 c[i + 1] == c[i]) {
        len = 2;  // << >> :: &&
      } else if (ch == '-' && i + 1 < n && c[i + 1] == '>') {
        len = 2;
      } else if (ch == '.' && i + 2 < n && c[i + 1] == '.' && c[i + 2] == '.') {
        len = 3;
      }
      push(i, i + len, Tok::Punct);
      i += len;
    }
  }
  void push(std::size_t b, std::size_t e, Tok k) {
    m_tok.push_back(Token{static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e), -1, k});
  }

  // ---- pass 2: brackets ----------------------------------------------------------------------
  static int bracket_index(char c) {
    switch (c) {
      case '(':
      case ')':
        return 0;
      case '[':
      case ']':
        return 1;
      case '{':
      case '}':
        return 2;
    }
    return -1;
  }
  static char closer_of(char open) { return open == '(' ? ')' : open == '[' ? ']' : '}'; }

  void match_brackets() {
    const std::size_t n = m_tok.size();
    std::vector<std::uint32_t> stack;
    std::size_t open_count[3] = {0, 0, 0};
    for (std::size_t t = 0; t < n; ++t) {
      if (m_tok[t].kind != Tok::Punct || m_tok[t].end - m_tok[t].begin != 1) continue;
      char ch = m_code[m_tok[t].begin];
      if (ch == '(' || ch == '[' || ch == '{') {
        stack.push_back(static_cast<std::uint32_t>(t));
        ++open_count[bracket_index(ch)];
        continue;
      }
      if (ch != ')' && ch != ']' && ch != '}') continue;
      int bi = bracket_index(ch);
      if (open_count[bi] == 0) {
        if (can_report())
          problem("GC2CL-E102", m_tok[t].begin,
                std::string("unbalanced '") + ch + "': no open bracket to close",
                "a bracket is missing earlier, or this one is extra");
        continue;
      }
      // Pop to the matching opener; anything above it was never closed.
      while (!stack.empty()) {
        std::uint32_t o = stack.back();
        stack.pop_back();
        char oc = m_code[m_tok[o].begin];
        --open_count[bracket_index(oc)];
        if (bracket_index(oc) == bi) {
          m_tok[o].match = static_cast<std::int32_t>(t);
          m_tok[t].match = static_cast<std::int32_t>(o);
          break;
        }
        if (can_report())
          problem("GC2CL-E101",
                m_tok[o].begin,
                std::string("unbalanced '") + oc + "' opened at " + where(m_tok[o].begin) +
                    " is not closed before '" + ch + "' at " + where(m_tok[t].begin),
                std::string("expected '") + closer_of(oc) + "'");
      }
    }
    // Still open at the end: report the outermost few (100k nested levels must not flood).
    for (std::size_t s = 0; s < stack.size() && m_out.problems.size() <= k_max_problems; ++s) {
      std::uint32_t o = stack[s];
      char oc = m_code[m_tok[o].begin];
      problem("GC2CL-E101", m_tok[o].begin,
              std::string("unbalanced '") + oc + "' opened at " + where(m_tok[o].begin) +
                  " is never closed",
              std::string("expected '") + closer_of(oc) + "' before the end of the file");
    }
  }

  // Index of the token just after the group opened at t (t itself + 1 when unmatched).
  std::size_t after_group(std::size_t t) const {
    return m_tok[t].match >= 0 ? static_cast<std::size_t>(m_tok[t].match) + 1 : t + 1;
  }

  // ---- includes ------------------------------------------------------------------------------
  void scan_includes() {
    const std::string& b = m_source.bytes();
    const std::size_t n = b.size();
    std::size_t line = 0;
    while (line < n) {
      std::size_t nl = b.find('\n', line);
      std::size_t line_end = nl == std::string::npos ? n : nl;
      std::size_t p = line;
      // Whitespace and comments may come before the '#' (`/* x */ #include`).
      while (p < line_end && (b[p] == ' ' || b[p] == '\t' ||
                              m_source.kind(p) == ByteKind::BlockComment))
        ++p;
      if (p < line_end && b[p] == '#' && m_source.kind(p) == ByteKind::Preprocessor) {
        // The directive runs to the first newline that is plain code (continuations and
        // multi-line comments inside it are followed).
        std::size_t e = p;
        while (e < n && !(b[e] == '\n' && m_source.kind(e) == ByteKind::Code)) ++e;
        handle_directive(p, e);
        line = e < n ? e + 1 : n;
        continue;
      }
      line = line_end + 1;
    }
  }

  void handle_directive(std::size_t hash, std::size_t end) {
    const std::string& b = m_source.bytes();
    // Read the directive's code characters, skipping comments and splices.
    auto skip_ws = [&](std::size_t q) {
      while (q < end) {
        ByteKind k = m_source.kind(q);
        if (k == ByteKind::BlockComment || k == ByteKind::LineComment || b[q] == ' ' ||
            b[q] == '\t' || b[q] == '\r' || b[q] == '\n' ||
            (b[q] == '\\' && q + 1 < end && (b[q + 1] == '\n' || b[q + 1] == '\r'))) {
          ++q;
          continue;
        }
        break;
      }
      return q;
    };
    std::size_t q = skip_ws(hash + 1);
    if (b.compare(q, 7, "include") != 0) return;
    std::size_t after = q + 7;
    if (after < end && is_ident_char(static_cast<unsigned char>(b[after]))) return;  // include_next
    Include inc;
    std::size_t last = end;
    while (last > hash && (b[last - 1] == '\r' || b[last - 1] == '\n')) --last;
    inc.span = Span{hash, last};
    q = skip_ws(after);
    if (q < end && (b[q] == '"' || b[q] == '<')) {
      char close = b[q] == '"' ? '"' : '>';
      std::size_t e = b.find(close, q + 1);
      if (e != std::string::npos && e < end) {
        inc.target = b.substr(q + 1, e - q - 1);
        inc.is_system = close == '>';
      }
    }
    m_out.includes.push_back(std::move(inc));
  }

  // ---- file scope ----------------------------------------------------------------------------
  static bool is_keyword_not_name(const std::string& s) {
    static const char* const k_words[] = {
        "if", "for", "while", "switch", "return", "sizeof", "do", "else", "case", "goto", "catch",
        "new", "delete", "throw", "alignof", "decltype", "typeid", "static_assert", "__attribute__",
        "__launch_bounds__", "__declspec", "alignas", "noexcept", "operator", "void", "int", "char",
        "short", "long", "float", "double", "signed", "unsigned", "bool", "const", "volatile",
        "static", "inline", "extern", "struct", "union", "enum", "class", "typedef", "template",
        "static_cast", "reinterpret_cast", "const_cast", "dynamic_cast", "__global__", "__device__",
        "__host__", "__shared__", "__constant__", "__inline__", "__forceinline__", "default",
        "using", "namespace", "auto", "register", "defined", "asm", "__asm__", "_Pragma",
        "__pragma"};
    // A hash set: this runs for every declaration the scan meets, and 70 string compares each
    // were 2% of a small export's translation.
    static const std::unordered_set<std::string_view> k_set(std::begin(k_words), std::end(k_words));
    return k_set.count(s) != 0;
  }
  static bool is_attribute_name(const std::string& s) {
    return s == "__launch_bounds__" || s == "__attribute__" || s == "__declspec" ||
           s == "alignas" || s == "__align__" || s == "__noinline__";
  }
  // These two run for every word of every parameter: by length first, so most names (real_T,
  // emxArray_real_T) are answered by one comparison.
  static bool is_builtin_type(const std::string& s) {
    switch (s.size()) {
      case 3: return s == "int";
      case 4: return s == "void" || s == "char" || s == "long" || s == "bool" || s == "auto";
      case 5: return s == "short" || s == "float" || s == "_Bool";
      case 6: return s == "double" || s == "signed";
      case 7: return s == "wchar_t";
      case 8: return s == "unsigned" || s == "char16_t" || s == "char32_t";
      default: return false;
    }
  }
  static bool is_cv_or_restrict(const std::string& s) {
    switch (s.size()) {
      case 5: return s == "const";
      case 8: return s == "volatile" || s == "restrict" || s == "register";
      case 10: return s == "__restrict";
      case 12: return s == "__restrict__";
      default: return false;
    }
  }

  // Joins tokens [a, e) into whitespace-normalised text, skipping those `skip` says to skip.
  template <typename Skip>
  std::string join(std::size_t a, std::size_t e, Skip skip) const {
    std::string out;
    std::string prev;
    for (std::size_t t = a; t < e; ++t) {
      if (skip(t)) continue;
      std::string s = text(t);
      bool glue = out.empty() || prev == "::" || s == "::" || s == "<" || s == ">" || s == ">>" ||
                  s == "," || s == ")" || s == "]" || prev == "<" || prev == "(" || prev == "[" ||
                  s == "[" ||
                  (s == "(" && !prev.empty() &&
                   (prev == ")" || is_ident_char(static_cast<unsigned char>(prev.back()))));
      if (!glue) out += ' ';
      out += s;
      prev = s;
    }
    return out;
  }

  // Source text of a span with comments and preprocessor bytes dropped and whitespace runs
  // collapsed to one space (literals are copied as they are).
  std::string normalise_span(Span span) const {
    const std::string& b = m_source.bytes();
    std::string out;
    out.reserve(span.size());
    bool pending_space = false;
    for (std::size_t i = span.begin; i < span.end && i < b.size(); ++i) {
      ByteKind k = m_source.kind(i);
      if (k == ByteKind::String || k == ByteKind::Char) {
        if (pending_space && !out.empty()) out += ' ';
        pending_space = false;
        out += b[i];
        continue;
      }
      if (k != ByteKind::Code || is_space(static_cast<unsigned char>(b[i]))) {
        pending_space = true;
        continue;
      }
      if (pending_space && !out.empty()) out += ' ';
      pending_space = false;
      out += b[i];
    }
    return out;
  }

  Span tok_span(std::size_t a, std::size_t e_inclusive) const {
    return Span{m_tok[a].begin, m_tok[e_inclusive].end};
  }

  struct Scope {
    std::size_t close;  // token index of the closing '}' (or npos when unmatched)
    bool extern_c;
  };

  void scan_file_scope() {
    const std::size_t n = m_tok.size();
    std::vector<Scope> scopes;
    std::size_t stmt = 0;
    bool pending_type = false;
    std::size_t type_begin = 0;
    std::string type_tag;
    bool type_is_typedef = false;
    std::size_t extern_c_depth = 0;  // open extern "C" scopes (a counter: scopes may nest deeply)
    auto in_extern_c = [&]() { return extern_c_depth > 0; };
    std::size_t eq_stmt = std::string::npos;  // the statement in which a top-level '=' was seen
    std::size_t t = 0;
    while (t < n) {
      if (m_tok[t].kind == Tok::Punct && m_tok[t].end - m_tok[t].begin == 1) {
        char ch = m_code[m_tok[t].begin];
        if (ch == '(' || ch == '[') {
          t = after_group(t);
          continue;
        }
        if (ch == '=') eq_stmt = stmt;
        if (ch == ';') {
          if (pending_type) {
            finish_type(type_begin, t, type_tag, type_is_typedef);
            pending_type = false;
          } else {
            declaration(stmt, t, in_extern_c());
          }
          stmt = t + 1;
          ++t;
          continue;
        }
        if (ch == '}') {
          if (!scopes.empty() && scopes.back().close == t) {
            if (scopes.back().extern_c) --extern_c_depth;
            scopes.pop_back();
          }
          // A stray '}' was reported by the bracket pass; start afresh after it.
          stmt = t + 1;
          pending_type = false;
          ++t;
          continue;
        }
        if (ch == '{') {
          std::size_t after = after_group(t);
          // extern "C" { / namespace X { : transparent scopes.
          if (t == stmt + 2 && is(stmt, "extern") && m_tok[stmt + 1].kind == Tok::String) {
            scopes.push_back(Scope{m_tok[t].match >= 0 ? static_cast<std::size_t>(m_tok[t].match)
                                                   : std::string::npos,
                                   true});
            ++extern_c_depth;
            stmt = ++t;
            continue;
          }
          if (t > stmt && is(stmt, "namespace") && namespace_name(stmt + 1, t)) {
            scopes.push_back(Scope{m_tok[t].match >= 0 ? static_cast<std::size_t>(m_tok[t].match)
                                                   : std::string::npos,
                                   false});
            stmt = ++t;
            continue;
          }
          if (pending_type) {  // `struct A {..} {` is junk: skip it
            t = m_tok[t].match < 0 ? n : after;
            continue;
          }
          if (eq_stmt == stmt) {  // initialiser: the ';' ends the declaration
            t = m_tok[t].match < 0 ? n : after;
            continue;
          }
          if (m_tok[t].match < 0) after = n;  // an unclosed block runs to the end of the file
          if (t > stmt && function_definition(stmt, t, in_extern_c())) {
            stmt = after;
            t = after;
            continue;
          }
          // struct/union/enum/class block?
          for (std::size_t k = stmt; k < t; ++k) {
            if (is(k, "struct") || is(k, "union") || is(k, "enum") || is(k, "class")) {
              pending_type = true;
              type_begin = stmt;
              type_is_typedef = is(stmt, "typedef");
              type_tag = (k + 1 < t && m_tok[k + 1].kind == Tok::Ident) ? text(k + 1) : "";
              break;
            }
          }
          if (!pending_type) stmt = after;  // some other block (a macro's body, junk)
          t = after;
          continue;
        }
      }
      ++t;
    }
    if (pending_type) finish_type(type_begin, n, type_tag, type_is_typedef);
  }

  // `namespace {`, `namespace coder {`, `namespace a::b {`, `inline namespace` aside.
  bool namespace_name(std::size_t a, std::size_t e) const {
    for (std::size_t k = a; k < e; ++k)
      if (m_tok[k].kind != Tok::Ident && !is(k, "::")) return false;
    return true;
  }

  bool has_top_level(std::size_t a, std::size_t e, char c) const {
    for (std::size_t t = a; t < e;) {
      if (punct(t, '(') || punct(t, '[')) {
        t = after_group(t);
        continue;
      }
      if (punct(t, c)) return true;
      ++t;
    }
    return false;
  }

  void finish_type(std::size_t begin, std::size_t semi, const std::string& tag,
                   bool is_typedef) {
    TypeBlock tb;
    std::size_t last = semi < m_tok.size() ? semi : m_tok.size() - 1;
    tb.decl = Span{m_tok[begin].begin, m_tok[last].end};
    tb.name = tag;
    if (is_typedef && semi < m_tok.size()) {
      // typedef struct {..} NAME; / NAME, *PNAME; / NAME[2]; : the first identifier after '}'.
      std::size_t close = semi;
      while (close > begin && !punct(close - 1, '}')) --close;
      for (std::size_t k = close; k < semi; ++k) {
        if (m_tok[k].kind == Tok::Ident) {
          tb.name = text(k);
          break;
        }
      }
    }
    m_out.types.push_back(std::move(tb));
  }

  // Qualifier/return-type analysis shared by definitions and prototypes. [a, e) is the whole
  // declaration before '{' or ';'. Returns false when it is not a function declaration.
  bool parse_function(std::size_t a, std::size_t e, bool extern_c, Function& f,
                      std::size_t& close_paren) {
    // Trailing decorations after the parameter list: __attribute__((..)), const, noexcept...
    std::size_t last = e;
    while (last > a) {
      std::size_t k = last - 1;
      if (punct(k, ')') && m_tok[k].match >= 0) {
        std::size_t o = static_cast<std::size_t>(m_tok[k].match);
        if (o > a && m_tok[o - 1].kind == Tok::Ident &&
            (is(o - 1, "__attribute__") || is(o - 1, "throw") || is(o - 1, "noexcept"))) {
          last = o - 1;
          continue;
        }
        break;
      }
      if (is(k, "const") || is(k, "noexcept") || is(k, "override") || is(k, "final")) {
        last = k;
        continue;
      }
      break;
    }
    if (last <= a || !punct(last - 1, ')') || m_tok[last - 1].match < 0) return false;
    close_paren = last - 1;
    std::size_t open = static_cast<std::size_t>(m_tok[close_paren].match);
    if (open <= a) return false;
    std::size_t name_tok = open - 1;
    if (m_tok[name_tok].kind != Tok::Ident) return false;
    std::string name = text(name_tok);
    if (is_keyword_not_name(name)) return false;
    // Prefix: qualifiers, attributes with groups, macro invocations (reset), return type.
    std::size_t start = a;
    std::vector<std::size_t> type_toks;
    Function fn;
    fn.is_extern_c = extern_c;
    bool global = false, device = false, host = false;
    for (std::size_t k = a; k < name_tok;) {
      const Token& tk = m_tok[k];
      if (tk.kind == Tok::Ident) {
        std::string s = text(k);
        if (k + 1 < name_tok && punct(k + 1, '(')) {
          std::size_t close = m_tok[k + 1].match >= 0 ? static_cast<std::size_t>(m_tok[k + 1].match) : name_tok;
          if (close >= name_tok) return false;
          if (is_attribute_name(s)) {
            if (s == "__launch_bounds__")
              fn.launch_bounds = normalise_span(Span{m_tok[k + 1].end, m_tok[close].begin});
            k = close + 1;
            continue;
          }
          // A function-like macro invocation before the declaration (no ';' after it).
          start = close + 1;
          type_toks.clear();
          fn.is_static = fn.is_inline = false;
          global = device = host = false;
          fn.launch_bounds.clear();
          k = close + 1;
          continue;
        }
        if (s == "static") {
          fn.is_static = true;
        } else if (s == "inline" || s == "__inline__" || s == "__forceinline__" ||
                   s == "__inline") {
          fn.is_inline = true;
        } else if (s == "__global__") {
          global = true;
        } else if (s == "__device__") {
          device = true;
        } else if (s == "__host__") {
          host = true;
        } else if (s == "extern") {
          if (k + 1 < name_tok && m_tok[k + 1].kind == Tok::String) {
            fn.is_extern_c = true;
            ++k;
          }
        } else if (s == "__noinline__" || s == "virtual" || s == "constexpr" ||
                   s == "explicit" || s == "friend") {
          // qualifiers that do not change what the function is
        } else if (s == "typedef" || s == "using" || s == "return" || s == "namespace") {
          return false;
        } else if (s == "template") {
          // template <...>: skip the parameter list
          std::size_t q = k + 1;
          if (q < name_tok && punct(q, '<')) {
            int depth = 0;
            for (; q < name_tok; ++q) {
              if (punct(q, '<')) ++depth;
              else if (punct(q, '>')) --depth;
              else if (is(q, ">>")) depth -= 2;
              if (depth <= 0) break;
            }
            k = q + 1;
            continue;
          }
        } else {
          type_toks.push_back(k);
        }
        ++k;
        continue;
      }
      if (punct(k, '[') && k + 1 < name_tok && punct(k + 1, '[') && tk.match >= 0 &&
          static_cast<std::size_t>(tk.match) < name_tok) {
        k = static_cast<std::size_t>(tk.match) + 1;  // [[nodiscard]] and other C++ attributes
        continue;
      }
      if (tk.kind == Tok::Punct) {
        std::string s = text(k);
        if (s == "*" || s == "&" || s == "&&" || s == "::" || s == "<" || s == ">" || s == "," ||
            s == ">>") {
          type_toks.push_back(k);
          ++k;
          continue;
        }
        return false;  // '=', '.', '->', '+', '[', a stray '(' ...: not a declaration
      }
      return false;  // numbers, strings (other than after extern), chars
    }
    // An out-of-line qualified name (`void coder::internal::f(...)`): the qualifier is part of
    // the name, not of the return type; `name` stays the simple identifier.
    for (std::size_t next = name_tok;
         type_toks.size() >= 2 && type_toks.back() + 1 == next && is(type_toks.back(), "::") &&
         type_toks[type_toks.size() - 2] + 2 == next &&
         m_tok[type_toks[type_toks.size() - 2]].kind == Tok::Ident;
         next -= 2) {
      type_toks.pop_back();
      type_toks.pop_back();
    }
    if (type_toks.empty()) return false;  // FOO(x) or a call: a function needs a return type
    // Parameters that start with a literal mean a call or direct initialisation, not a function;
    // a literal template argument (`coder::gpu_array<real_T, 2> x`) is not one.
    int angle = 0;
    for (std::size_t k = open + 1; k < close_paren; ++k) {
      if (punct(k, '<') && m_tok[k - 1].kind == Tok::Ident) ++angle;
      else if (punct(k, '>') && angle > 0) --angle;
      else if (is(k, ">>")) angle = std::max(0, angle - 2);
      if (angle > 0) continue;
      if (m_tok[k].kind == Tok::Number || m_tok[k].kind == Tok::String ||
          m_tok[k].kind == Tok::Char)
        if (k == open + 1 || punct(k - 1, ',')) return false;
    }
    fn.kind = global ? FunctionKind::Global
              : device && host ? FunctionKind::HostDevice
              : device ? FunctionKind::Device
                       : FunctionKind::Host;
    fn.name = name;
    fn.name_span = tok_span(name_tok, name_tok);
    // Return type: what is left of the prefix (`const real_T *` keeps its const: it is part of
    // the type).
    std::string rt;
    {
      std::string out, prev;
      for (std::size_t idx = 0; idx < type_toks.size(); ++idx) {
        std::size_t k = type_toks[idx];
        std::string s = text(k);
        bool glue = out.empty() || prev == "::" || s == "::" || s == "<" || s == ">" ||
                    s == ">>" || s == "," || prev == "<";
        if (!glue) out += ' ';
        out += s;
        prev = s;
      }
      rt = out;
    }
    fn.return_type = rt;
    fn.decl.begin = m_tok[start].begin;
    fn.params_span = Span{m_tok[open].end, m_tok[close_paren].begin};
    fn.signature = Span{m_tok[start].begin, m_tok[close_paren].end};
    parse_params(open, close_paren, fn.params);
    f = std::move(fn);
    return true;
  }

  bool function_definition(std::size_t a, std::size_t brace, bool extern_c) {
    Function fn;
    std::size_t close_paren = 0;
    if (!parse_function(a, brace, extern_c, fn, close_paren)) return false;
    fn.is_definition = true;
    std::size_t end_tok = m_tok[brace].match >= 0 ? static_cast<std::size_t>(m_tok[brace].match) : 0;
    std::size_t body_end = m_tok[brace].match >= 0 ? m_tok[end_tok].end : m_code.size();
    fn.body = Span{m_tok[brace].begin, body_end};
    fn.decl.end = body_end;
    m_out.functions.push_back(std::move(fn));
    return true;
  }

  void declaration(std::size_t a, std::size_t semi, bool extern_c) {
    if (semi <= a) return;
    Function fn;
    std::size_t close_paren = 0;
    if (!has_top_level(a, semi, '=') && parse_function(a, semi, extern_c, fn, close_paren)) {
      fn.is_definition = false;
      fn.decl.end = m_tok[semi].end;
      m_out.functions.push_back(std::move(fn));
      return;
    }
    global_var(a, semi);
  }

  void global_var(std::size_t a, std::size_t semi) {
    std::string qualifier;
    bool is_static = false;
    std::size_t first = a;
    std::vector<std::size_t> type_toks;
    std::size_t name_tok = std::string::npos;
    std::size_t k = a;
    for (; k < semi; ++k) {
      if (m_tok[k].kind == Tok::Ident) {
        std::string s = text(k);
        if (s == "__constant__" || s == "__device__" || s == "__shared__") {
          if (qualifier.empty() || s == "__constant__" || s == "__shared__") qualifier = s;
          continue;
        }
        if (s == "static") {
          is_static = true;
          continue;
        }
        if (s == "extern" || s == "const" || s == "volatile" || s == "__managed__") continue;
        if (is_attribute_name(s) && k + 1 < semi && punct(k + 1, '(')) {
          k = after_group(k + 1) - 1;
          continue;
        }
        if (s == "typedef") return;
        // The name is the identifier followed by '[', '=', ',', ';' (or a ctor-style '(').
        if (k + 1 <= semi && (k + 1 == semi || punct(k + 1, '[') || punct(k + 1, '=') ||
                              punct(k + 1, ','))) {
          name_tok = k;
          break;
        }
        type_toks.push_back(k);
        continue;
      }
      if (punct(k, '*') || is(k, "::") || punct(k, '<') || punct(k, '>') || punct(k, '&')) {
        type_toks.push_back(k);
        continue;
      }
      if (punct(k, '(')) {  // T (*p)[N]: not one of ours (device globals are plain)
        break;
      }
    }
    if (qualifier.empty() || name_tok == std::string::npos) return;
    GlobalVar g;
    g.decl = Span{m_tok[first].begin, m_tok[semi].end};
    g.qualifier = qualifier;
    g.is_static = is_static;
    g.name = text(name_tok);
    std::string out, prev;
    for (std::size_t t : type_toks) {
      std::string s = text(t);
      bool glue = out.empty() || prev == "::" || s == "::" || s == "<" || s == ">" || prev == "<";
      if (!glue) out += ' ';
      out += s;
      prev = s;
    }
    g.type = out;
    if (name_tok + 1 < semi && punct(name_tok + 1, '[')) {
      g.is_array = true;
      std::size_t close = m_tok[name_tok + 1].match >= 0 ? static_cast<std::size_t>(m_tok[name_tok + 1].match) : semi;
      // Multi-dimensional: "2][3" (everything between the first '[' and the last ']').
      while (close + 1 < semi && punct(close + 1, '[') && m_tok[close + 1].match >= 0)
        close = static_cast<std::size_t>(m_tok[close + 1].match);
      g.array_extent = normalise_span(Span{m_tok[name_tok + 1].end, m_tok[close].begin});
    }
    m_out.globals.push_back(std::move(g));
  }

  // ---- parameters ----------------------------------------------------------------------------
  void parse_params(std::size_t open, std::size_t close, std::vector<Param>& params) {
    // Split at commas outside brackets and template angle brackets (a comparison cannot appear
    // in a parameter list outside brackets, so every '<' after a name is a template).
    std::vector<std::pair<std::size_t, std::size_t>> parts;
    std::size_t start = open + 1;
    int angle = 0;
    for (std::size_t k = open + 1; k < close;) {
      if (punct(k, '(') || punct(k, '[') || punct(k, '{')) {
        k = std::min(after_group(k), close);
        continue;
      }
      if (punct(k, '<')) ++angle;
      else if (punct(k, '>') && angle > 0) --angle;
      else if (is(k, ">>")) angle = std::max(0, angle - 2);
      else if (punct(k, ',') && angle == 0) {
        parts.emplace_back(start, k);
        start = k + 1;
      }
      ++k;
    }
    parts.emplace_back(start, close);
    if (parts.size() == 1 && (parts[0].first == parts[0].second ||
                              (parts[0].second == parts[0].first + 1 && is(parts[0].first, "void"))))
      return;  // () or (void)
    for (const auto& part : parts) {
      Param p;
      if (part.first >= part.second) {
        params.push_back(p);  // an empty slot (f(a,,b)): keep positions honest
        continue;
      }
      parse_param(part.first, part.second, p);
      params.push_back(std::move(p));
    }
  }

  void parse_param(std::size_t a, std::size_t e, Param& p) {
    p.span = Span{m_tok[a].begin, m_tok[e - 1].end};
    // Default value (C++): cut at top-level '='.
    for (std::size_t k = a; k < e;) {
      if (punct(k, '(') || punct(k, '[') || punct(k, '{')) {
        k = std::min(after_group(k), e);
        continue;
      }
      if (punct(k, '=')) {
        e = k;
        break;
      }
      ++k;
    }
    if (e == a + 1 && is(a, "...")) {
      p.type = "...";
      return;
    }
    // Array suffix(es): name[extent] / name[] / name[2][3].
    std::size_t end = e;
    std::size_t first_bracket = std::string::npos, last_bracket = std::string::npos;
    while (end > a && punct(end - 1, ']') && m_tok[end - 1].match >= 0 &&
           static_cast<std::size_t>(m_tok[end - 1].match) >= a) {
      if (last_bracket == std::string::npos) last_bracket = end - 1;
      first_bracket = static_cast<std::size_t>(m_tok[end - 1].match);
      end = first_bracket;
    }
    if (first_bracket != std::string::npos) {
      p.is_array = true;
      p.array_extent =
          normalise_span(Span{m_tok[first_bracket].end, m_tok[last_bracket].begin});
    }
    // Function pointer / pointer-to-array declarator: T (*name)(args) or T (*name)[N].
    std::size_t group = std::string::npos;
    for (std::size_t k = a; k < end; ++k)
      if (punct(k, '(') && m_tok[k].match >= 0 && k > a) {
        group = k;
        break;
      }
    std::vector<std::size_t> words;  // identifiers that are not cv/restrict qualifiers
    if (group != std::string::npos) {
      std::size_t gclose = static_cast<std::size_t>(m_tok[group].match);
      for (std::size_t k = group + 1; k < gclose && k < end; ++k) {
        if (punct(k, '*')) ++p.pointer_depth;
        if (m_tok[k].kind == Tok::Ident && !is_cv_or_restrict(text(k))) p.name = text(k);
      }
      for (std::size_t k = a; k < group; ++k)
        if (is(k, "const")) p.is_const = true;
      p.type = join(a, end, [&](std::size_t k) {
        return is(k, "const") || (m_tok[k].kind == Tok::Ident && text(k) == p.name &&
                                  k > group && k < gclose);
      });
      return;
    }
    for (std::size_t k = a; k < end; ++k) {
      if (m_tok[k].kind == Tok::Ident) {
        std::string s = text(k);
        if (s == "const") {
          p.is_const = true;
          continue;
        }
        if (is_cv_or_restrict(s)) continue;
        words.push_back(k);
      } else if (punct(k, '*')) {
        ++p.pointer_depth;
      } else if (punct(k, '&') || is(k, "&&")) {
        p.is_reference = true;
      }
    }
    // The last word names the parameter unless it is the type itself: `real_T` or `struct S`
    // alone (no type word before it) and builtin words (`long long`) are unnamed parameters.
    std::size_t name_tok = std::string::npos;
    if (!words.empty()) {
      std::size_t last = words.back();
      std::size_t type_words = 0;
      for (std::size_t w : words)
        if (w != last && !is(w, "struct") && !is(w, "union") && !is(w, "enum") &&
            !is(w, "class") && !is(w, "typename"))
          ++type_words;
      if (!is_builtin_type(text(last)) && type_words >= 1) name_tok = last;
    }
    if (name_tok != std::string::npos) p.name = text(name_tok);
    p.type = join(a, end, [&](std::size_t k) {
      if (k == name_tok) return true;
      if (m_tok[k].kind == Tok::Ident && is_cv_or_restrict(text(k))) return true;
      return punct(k, '*') || punct(k, '&') || is(k, "&&");
    });
  }

  // ---- launches ------------------------------------------------------------------------------
  // The kernel name before '<<<' at token t: `k<<<` or a template `k<float, 2><<<`.
  std::size_t launch_name(std::size_t t) const {
    if (t == 0) return std::string::npos;
    if (m_tok[t - 1].kind == Tok::Ident) return t - 1;
    if (!punct(t - 1, '>') && !is(t - 1, ">>")) return std::string::npos;
    int depth = 0;
    // Bounded walk back: template argument lists are short.
    for (std::size_t k = t; k > 0 && t - k < 64; --k) {
      std::size_t q = k - 1;
      if (punct(q, '>')) ++depth;
      else if (is(q, ">>")) depth += 2;
      else if (punct(q, '<')) --depth;
      else if (punct(q, ';') || punct(q, '{') || punct(q, '}')) return std::string::npos;
      if (depth == 0)
        return q > 0 && m_tok[q - 1].kind == Tok::Ident ? q - 1 : std::string::npos;
    }
    return std::string::npos;
  }

  void scan_launches() {
    const std::size_t n = m_tok.size();
    // Function bodies in source order, for enclosing_function.
    std::vector<std::size_t> defs;
    for (std::size_t f = 0; f < m_out.functions.size(); ++f)
      if (m_out.functions[f].is_definition) defs.push_back(f);
    for (std::size_t t = 0; t < n; ++t) {
      if (m_tok[t].kind != Tok::Punct || !is(t, "<<<")) continue;
      std::size_t name_tok = launch_name(t);
      if (name_tok == std::string::npos) {
        problem("GC2CL-E105", m_tok[t].begin, "'<<<' without a kernel name before it",
                "a launch is written NAME<<<grid, block>>>(args);");
        continue;
      }
      // Find the '>>>' at this bracket level.
      std::size_t k = t + 1;
      std::size_t close = std::string::npos;
      while (k < n) {
        if (punct(k, '(') || punct(k, '[') || punct(k, '{')) {
          if (m_tok[k].match < 0) break;
          k = after_group(k);
          continue;
        }
        if (is(k, ">>>")) {
          close = k;
          break;
        }
        if (punct(k, ';') || punct(k, '}') || punct(k, ')') || punct(k, ']') || is(k, "<<<"))
          break;
        ++k;
      }
      if (close == std::string::npos) {
        problem("GC2CL-E105", m_tok[t].begin,
                "launch of '" + text(name_tok) + "': '<<<' is not closed by '>>>'",
                "a launch is written NAME<<<grid, block>>>(args);");
        continue;
      }
      Launch l;
      l.kernel = text(name_tok);
      l.name_span = tok_span(name_tok, name_tok);
      Span cfg{m_tok[t].end, m_tok[close].begin};
      for (Span s : split_top_level(m_code, cfg)) {
        l.config_spans.push_back(s);
        l.config.push_back(normalise_span(s));
      }
      std::size_t open = close + 1;
      if (open >= n || !punct(open, '(') || m_tok[open].match < 0) {
        problem("GC2CL-E103",
                m_tok[close].begin,
                "launch of '" + l.kernel + "' has no argument list after '>>>'",
                "a launch is written NAME<<<grid, block>>>(args);");
        t = close;
        continue;
      }
      std::size_t rparen = static_cast<std::size_t>(m_tok[open].match);
      Span args{m_tok[open].end, m_tok[rparen].begin};
      for (Span s : split_top_level(m_code, args)) {
        l.arg_spans.push_back(s);
        l.args.push_back(normalise_span(s));
      }
      if (rparen + 1 >= n || !punct(rparen + 1, ';')) {
        problem("GC2CL-E103", m_tok[rparen].begin,
                "launch of '" + l.kernel + "' is not terminated by ';'",
                "add ';' after the argument list");
        l.statement = Span{m_tok[name_tok].begin, m_tok[rparen].end};
      } else {
        l.statement = Span{m_tok[name_tok].begin, m_tok[rparen + 1].end};
      }
      // Enclosing function: the last definition whose body starts before the launch.
      std::size_t off = m_tok[name_tok].begin;
      auto it = std::upper_bound(defs.begin(), defs.end(), off, [&](std::size_t o, std::size_t f) {
        return o < m_out.functions[f].body.begin;
      });
      if (it != defs.begin()) {
        std::size_t f = *(it - 1);
        if (off < m_out.functions[f].body.end) l.enclosing_function = static_cast<int>(f);
      }
      m_out.launches.push_back(std::move(l));
      t = rparen;
    }
  }

  const SourceText& m_source;
  const std::string& m_code;
  Structure m_out;
  std::vector<Token> m_tok;
};

}  // namespace

Structure scan_structure(const SourceText& source) { return Scanner(source).run(); }

std::vector<Span> split_top_level(const std::string& code_view, Span inside) {
  std::vector<Span> out;
  const std::size_t end = std::min(inside.end, code_view.size());
  std::size_t begin = std::min(inside.begin, end);
  auto trimmed = [&](std::size_t b, std::size_t e) {
    while (b < e && is_space(static_cast<unsigned char>(code_view[b]))) ++b;
    while (e > b && is_space(static_cast<unsigned char>(code_view[e - 1]))) --e;
    return Span{b, e};
  };
  {
    Span all = trimmed(begin, end);
    if (all.empty()) return out;
  }
  // Depth over () [] {}, plus angle brackets opened right after a cast keyword (static_cast<T>),
  // which may nest (<A<B>>). Other '<' are comparisons or shifts.
  std::size_t depth = 0;
  int angle = 0;                         // '<' nesting inside the current cast angle group
  std::size_t part = begin;
  auto preceded_by_cast = [&](std::size_t lt) {
    std::size_t e = lt;
    while (e > begin && is_space(static_cast<unsigned char>(code_view[e - 1]))) --e;
    std::size_t b = e;
    while (b > begin && is_ident_char(static_cast<unsigned char>(code_view[b - 1]))) --b;
    std::string word = code_view.substr(b, e - b);
    return word == "static_cast" || word == "reinterpret_cast" || word == "const_cast" ||
           word == "dynamic_cast";
  };
  for (std::size_t i = begin; i < end; ++i) {
    char c = code_view[i];
    if (angle > 0) {
      // Inside cast<...>: only angle brackets matter (T may be `int (*)[4]`, parentheses nest).
      if (c == '<') ++angle;
      else if (c == '>') --angle;
      continue;
    }
    switch (c) {
      case '(':
      case '[':
      case '{':
        ++depth;
        break;
      case ')':
      case ']':
      case '}':
        if (depth > 0) --depth;
        break;
      case '<':
        if (preceded_by_cast(i)) angle = 1;
        break;
      case ',':
        if (depth == 0) {
          out.push_back(trimmed(part, i));
          part = i + 1;
        }
        break;
      default:
        break;
    }
  }
  out.push_back(trimmed(part, end));
  return out;
}

}  // namespace gc2cl
