// Fuzz target: the byte mask (SourceText) and the structure scan (scan_structure) on arbitrary
// bytes. Besides "no crash, no sanitizer report" it checks the invariants the rest of the engine
// relies on: views are the same length as the bytes, newlines survive at their offsets, every span
// the scan returns lies inside the text and is ordered, and every problem is located.
#include <cstdint>
#include <cstdio>
#include <string>

#include "fuzz_check.h"
#include "source_text.h"
#include "structure.h"

namespace {

using gc2cl::Span;

void check_span(const Span& s, std::size_t size, const char* what) {
  FUZZ_CHECK(s.begin <= s.end, what);
  FUZZ_CHECK(s.end <= size, what);
}

void check_inside(const Span& inner, const Span& outer, const char* what) {
  if (inner.empty()) return;  // empty spans (absent parts) carry no position guarantee
  FUZZ_CHECK(outer.begin <= inner.begin && inner.end <= outer.end, what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  gc2cl::SourceText text("fuzz.cu", bytes);

  FUZZ_CHECK(text.bytes() == bytes, "bytes are kept unaltered");
  FUZZ_CHECK(text.mask().size() == size, "one mask entry per byte");
  FUZZ_CHECK(text.code_view().size() == size, "code_view has the bytes' length");
  FUZZ_CHECK(text.code_and_preprocessor_view().size() == size, "pp view has the bytes' length");
  std::size_t newlines = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = bytes[i];
    const char v = text.code_view()[i];
    if (c == '\n') {
      ++newlines;
      FUZZ_CHECK(v == '\n', "newlines survive in code_view");
    }
    if (text.is_code(i)) {
      FUZZ_CHECK(v == c, "code bytes are kept in code_view");
    } else if (c != '\n') {
      const gc2cl::ByteKind k = text.kind(i);
      const bool quote = (k == gc2cl::ByteKind::String && c == '"') ||
                         (k == gc2cl::ByteKind::Char && c == '\'');
      if (!(v == ' ' || (quote && v == c))) {
        std::fprintf(stderr, "offset %zu: byte 0x%02x kind %d shows as 0x%02x in code_view\n", i,
                     static_cast<unsigned char>(c), static_cast<int>(k),
                     static_cast<unsigned char>(v));
      }
      FUZZ_CHECK(v == ' ' || (quote && v == c), "non-code bytes are blanked in code_view");
    }
  }
  FUZZ_CHECK(text.line_count() >= 1, "at least one line");
  FUZZ_CHECK(text.line_count() == newlines + 1, "line index counts every newline");
  // line_col is monotonic and in range; sample to keep each run fast on big inputs.
  const std::size_t step = size > 4096 ? size / 1024 : 1;
  gc2cl::LineCol previous{1, 0};
  for (std::size_t i = 0; i <= size; i += step) {
    const gc2cl::LineCol lc = text.line_col(i);
    FUZZ_CHECK(lc.line >= 1 && static_cast<std::size_t>(lc.line) <= text.line_count(),
               "line in range");
    FUZZ_CHECK(lc.col >= 1, "col is 1-based");
    FUZZ_CHECK(lc.line > previous.line || (lc.line == previous.line && lc.col > previous.col),
               "line_col increases with the offset");
    previous = lc;
  }
  if (text.has_unterminated_literal()) {
    FUZZ_CHECK(text.unterminated_offset() < size || size == 0, "unterminated offset in range");
  }

  const gc2cl::Structure st = gc2cl::scan_structure(text);
  std::size_t last_begin = 0;
  for (const gc2cl::Function& f : st.functions) {
    check_span(f.decl, size, "function decl");
    check_span(f.name_span, size, "function name");
    check_span(f.params_span, size, "function params");
    check_span(f.signature, size, "function signature");
    check_span(f.body, size, "function body");
    check_inside(f.name_span, f.decl, "name inside decl");
    check_inside(f.params_span, f.decl, "params inside decl");
    check_inside(f.body, f.decl, "body inside decl");
    FUZZ_CHECK(f.decl.begin >= last_begin, "functions in source order");
    last_begin = f.decl.begin;
    FUZZ_CHECK(!f.name.empty(), "a function has a name");
    if (f.is_definition) {
      FUZZ_CHECK(!f.body.empty(), "a definition has a body");
      FUZZ_CHECK(bytes[f.body.begin] == '{', "a body starts with its brace");
      // structure.h says '{' .. '}'; a body whose brace never closes runs to the end of the file
      // instead, and then the scan must have reported it.
      FUZZ_CHECK(bytes[f.body.end - 1] == '}' || (f.body.end == size && !st.problems.empty()),
                 "a body ends with its brace, or an unclosed one is reported");
    }
    for (const gc2cl::Param& p : f.params) {
      check_span(p.span, size, "param span");
      check_inside(p.span, f.params_span, "param inside params");
      FUZZ_CHECK(p.pointer_depth >= 0, "pointer depth");
    }
  }
  for (const gc2cl::GlobalVar& g : st.globals) check_span(g.decl, size, "global decl");
  for (const gc2cl::TypeBlock& t : st.types) check_span(t.decl, size, "type decl");
  for (const gc2cl::Include& inc : st.includes) check_span(inc.span, size, "include span");
  for (const gc2cl::Launch& l : st.launches) {
    check_span(l.statement, size, "launch statement");
    check_span(l.name_span, size, "launch name");
    check_inside(l.name_span, l.statement, "launch name inside statement");
    FUZZ_CHECK(l.config.size() == l.config_spans.size(), "one span per config entry");
    FUZZ_CHECK(l.args.size() == l.arg_spans.size(), "one span per argument");
    for (const Span& s : l.config_spans) {
      check_span(s, size, "config span");
      check_inside(s, l.statement, "config inside statement");
    }
    for (const Span& s : l.arg_spans) {
      check_span(s, size, "arg span");
      check_inside(s, l.statement, "arg inside statement");
    }
    FUZZ_CHECK(l.enclosing_function >= -1 &&
                   l.enclosing_function < static_cast<int>(st.functions.size()),
               "enclosing function index");
  }
  for (const gc2cl::Diagnostic& d : st.problems) {
    FUZZ_CHECK(!d.code.empty(), "a problem has a code");
    FUZZ_CHECK(d.line >= 1 && static_cast<std::size_t>(d.line) <= text.line_count(),
               "a problem is located on an existing line");
    FUZZ_CHECK(!gc2cl::format_diagnostic(d).empty(), "a problem formats");
  }
  return 0;
}
