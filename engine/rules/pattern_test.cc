// Holes: what each kind matches, across line breaks, with comments and strings inside.
#include <catch2/catch.hpp>

#include "rules/pattern.h"

namespace gc2cl {
namespace {

// "name=value;..." for the first match in `text` (code view of a real SourceText), "" if none.
std::string first_match(const std::string& pattern, const std::string& text) {
  std::string error;
  auto p = Pattern::compile(pattern, &error);
  REQUIRE(p);
  SourceText st("t.cu", text);
  MatchSubject subject{st.code_view(), st.mask().data()};
  PatternMatch m;
  if (!p->find(subject, 0, &m)) return "";
  std::string out = "[" + text.substr(m.span.begin, m.span.size()) + "]";
  for (const HoleValue& h : m.holes) {
    out += " " + h.name + "=" + text.substr(h.span.begin, h.span.size());
  }
  return out;
}

TEST_CASE("holes match their kinds") {
  struct Case {
    const char* pattern;
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"\\bthreadIdx\\.${a}", "x = threadIdx.y;", "[threadIdx.y] a=y"},
      {"\\bthreadIdx\\.${a}", "x = mythreadIdx.y;", ""},
      {"f\\(${n:number}\\)", "f(8000000ULL)", "[f(8000000ULL)] n=8000000ULL"},
      {"f\\(${n:number}\\)", "f(1.5e-3f)", "[f(1.5e-3f)] n=1.5e-3f"},
      {"f\\(${n:number}\\)", "f(0x1F)", "[f(0x1F)] n=0x1F"},
      {"\\(${t:type}\\)\\s*&", "p = (const unsigned int *)&x;",
       "[(const unsigned int *)&] t=const unsigned int *"},
      {"${t:type}\\s+${v}\\s*;", "unsigned int x;", "[unsigned int x;] t=unsigned int v=x"},
      // balanced groups: nesting, line breaks, brackets in comments and strings ignored
      {"\\bcudaFree${a:parens}", "cudaFree(*(T(*)[4]) &(*gpu_y)[off]);",
       "[cudaFree(*(T(*)[4]) &(*gpu_y)[off])] a=*(T(*)[4]) &(*gpu_y)[off]"},
      {"\\bf\\s*${a:parens}", "f\n  (a, /* ) */ \")\",\n   g(b));",
       "[f\n  (a, /* ) */ \")\",\n   g(b))] a=a, /* ) */ \")\",\n   g(b)"},
      {"\\bstatic_cast${t:angles}${e:parens}", "static_cast<unsigned int>(x >> 2)",
       "[static_cast<unsigned int>(x >> 2)] t=unsigned int e=x >> 2"},
      {"a${b:brackets}", "a[i[j]] = 1;", "[a[i[j]]] b=i[j]"},
      {"\\bdo${b:braces}", "do { if (x) { y(); } } while (0);", "[do { if (x) { y(); } }] b= if (x) { y(); } "},
      // arguments: split at top-level commas only, trimmed, across lines
      {"\\bcudaMemcpy\\(${d:arg},${s:arg},${n:arg},${k:arg}\\)",
       "cudaMemcpy(&x[0], *gpu_x,\n           f(a, b) /* , */, cudaMemcpyDeviceToHost);",
       "[cudaMemcpy(&x[0], *gpu_x,\n           f(a, b) /* , */, cudaMemcpyDeviceToHost)] "
       "d=&x[0] s=*gpu_x n=f(a, b) k=cudaMemcpyDeviceToHost"},
      {"\\bg\\(${all:args}\\)", "g(a, (b, c), \"x)\")", "[g(a, (b, c), \"x)\")] all=a, (b, c), \"x)\""},
      {"\\bg\\(${all:args}\\)", "g( )", "[g( )] all="},
      {"\\bg\\(${one:arg}\\)", "g( )", ""},
      {"\\bg\\(${one:arg}\\)", "g(a; b)", ""},
      // the construct inside a comment or a string is not seen
      {"\\bcudaFree${a:parens}", "// cudaFree(x)\n\"cudaFree(y)\"", ""},
      // a later failure resumes the search: the second call is found
      {"\\bh${a:parens}\\s*;", "h(1) + 2; h(3);", "[h(3);] a=3"},
      // plain named groups are holes
      {"\\bmw(?P<which>Get\\w+)\\(\\)", "i = mwGetGlobalThreadIndex();",
       "[mwGetGlobalThreadIndex()] which=GetGlobalThreadIndex"},
      // a pattern starting with a bracket hole
      {"${a:parens}\\s*\\?", "x = (a > b) ? a : b;", "[(a > b) ?] a=a > b"},
  };
  for (const Case& c : cases) {
    INFO("pattern " << c.pattern << " on " << c.text);
    CHECK(first_match(c.pattern, c.text) == c.expected);
  }
}

TEST_CASE("pattern compile errors") {
  struct Case {
    const char* pattern;
    const char* error;
  };
  const Case cases[] = {
      {"a(b", "invalid RE2 pattern: missing ): a(b"},
      {"f${a:parens}${a}", "hole 'a' is defined twice"},
      {"${a:args}x", "a pattern cannot start with an 'args' hole"},
      {"f${1a}", "invalid hole name '1a' in '${1a}'"},
      {"f${a", "unterminated hole '${' at offset 1"},
  };
  for (const Case& c : cases) {
    std::string error;
    INFO(c.pattern);
    CHECK(Pattern::compile(c.pattern, &error) == nullptr);
    CHECK(error == c.error);
  }
}

TEST_CASE("required literals prefilter") {
  std::string error;
  CHECK(Pattern::compile("\\bcudaMemcpy\\s*\\(${a:args}\\)", &error)->required_literal() ==
        "cudaMemcpy");
  CHECK(Pattern::compile("${k}\\s*<<<", &error)->required_literal() == "<<<");
  CHECK(Pattern::compile("a|b", &error)->required_literal().empty());
  CHECK(Pattern::compile("\\bfoo?bar", &error)->required_literal() == "bar");
}

}  // namespace
}  // namespace gc2cl
