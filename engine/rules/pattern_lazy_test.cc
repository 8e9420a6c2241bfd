// Patterns parsed without RE2 (Pattern::parse, for a validated ruleset): the RE2s are built on the
// first find() that needs them, from any thread, and the pattern then matches as a compiled one.
#include <catch2/catch.hpp>

#include <thread>

#include "rules/pattern.h"

namespace gc2cl {
namespace {

// Every match of `p` in `text`, with its holes, as text.
std::string all_matches(const Pattern& p, const std::string& text) {
  SourceText st("t.cu", text);
  MatchSubject subject{st.code_view(), st.mask().data()};
  std::string out;
  PatternMatch m;
  for (std::size_t from = 0; from <= text.size() && p.find(subject, from, &m); from = m.span.end + (m.span.empty() ? 1 : 0)) {
    out += "[" + text.substr(m.span.begin, m.span.size()) + "]";
    for (const HoleValue& h : m.holes) out += " " + h.name + "=" + text.substr(h.span.begin, h.span.size());
    out += "\n";
  }
  return out;
}

const char* k_patterns[] = {
    "\\bthreadIdx\\s*\\.\\s*${axis}\\b",
    "\\b(?P<f>atomicAdd|atomicSub|atomicExch)\\s*\\(",
    "\\bstatic_cast\\s*${t:angles}\\s*${e:parens}",
    "\\b${t:type}\\s+${x}\\s*${v:braces}\\s*;",
    "\\b(?:(?P<u>unsigned)\\s+)?long\\s+long(?:\\s+int)?\\b",
    "\\bcuda(?P<what>Memcpy|Free)\\b",
    "\\bcudaMemcpy\\s*\\(${a:args}\\)",
    "${k}\\s*<<<",
    "[(]\\s*(?P<n>\\w+)\\s*[)]",
};

const char* k_text =
    "#include <cuda_runtime.h>\n"
    "__global__ void k(float* a) {\n"
    "  int i = threadIdx.x + blockIdx.y;  // threadIdx.z in a comment\n"
    "  atomicAdd(&a[i], static_cast<float>(i));\n"
    "  unsigned long long n = (i);\n"
    "  float v{1.0f};\n"
    "}\n"
    "void h() { cudaMemcpy(a, b, n, kind); k<<<1, 2>>>(a); }\n";

TEST_CASE("a parsed pattern matches as a compiled one, building its RE2s on first use", "[rules][lazy]") {
  for (const char* source : k_patterns) {
    INFO(source);
    std::string error;
    auto eager = Pattern::compile(source, &error);
    REQUIRE(eager);
    auto lazy = Pattern::parse(source, &error);
    REQUIRE(lazy);
    CHECK(eager->regexes_built());
    CHECK_FALSE(lazy->regexes_built());
    CHECK(eager->parse_agrees());
    CHECK(lazy->hole_names() == eager->hole_names());
    CHECK(lazy->required_literal() == eager->required_literal());
    const std::string expected = all_matches(*eager, k_text);
    CHECK_FALSE(expected.empty());
    CHECK(all_matches(*lazy, k_text) == expected);
    CHECK(lazy->regexes_built());
  }
}

TEST_CASE("a parsed pattern is not built for a text that cannot hold a match", "[rules][lazy]") {
  std::string error;
  auto literal = Pattern::parse("\\bthreadIdx\\s*\\.\\s*${axis}\\b", &error);
  auto alternatives = Pattern::parse("\\b(?P<f>atomicAdd|atomicSub|atomicExch)\\s*\\(", &error);
  REQUIRE(literal);
  REQUIRE(alternatives);
  CHECK(alternatives->any_of_literals() == std::vector<std::string>{"atomicAdd", "atomicSub", "atomicExch"});
  const std::string text = "int f(int x) { return g(x); }  // threadIdx.x, atomicAdd( in a comment\n";
  CHECK(all_matches(*literal, text).empty());
  CHECK(all_matches(*alternatives, text).empty());
  CHECK_FALSE(literal->regexes_built());
  CHECK_FALSE(alternatives->regexes_built());
  CHECK(all_matches(*alternatives, "atomicSub(p, 1);") == "[atomicSub(] f=atomicSub\n");
  CHECK(alternatives->regexes_built());
}

TEST_CASE("threads sharing a parsed pattern build it once and all match", "[rules][lazy]") {
  std::string error;
  auto eager = Pattern::compile("\\bstatic_cast\\s*${t:angles}\\s*${e:parens}", &error);
  auto lazy = Pattern::parse("\\bstatic_cast\\s*${t:angles}\\s*${e:parens}", &error);
  REQUIRE(lazy);
  const std::string expected = all_matches(*eager, k_text);
  std::vector<std::string> got(8);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20; ++i) got[t] = all_matches(*lazy, k_text);
    });
  }
  for (std::thread& th : threads) th.join();
  for (const std::string& g : got) CHECK(g == expected);
}

TEST_CASE("hole names read without RE2 are RE2's, groups in classes and quotes not counted", "[rules][lazy]") {
  const char* sources[] = {
      "\\[(?P<a>\\w+)\\]\\Q(?P<b>\\E${c}",
      "[(?P<x>](?P<y>z)",
      "[]a(?P<q>](?P<r>b)",
      "(?P<p>x)${s:parens}(?P<t>y)",
  };
  for (const char* source : sources) {
    INFO(source);
    std::string error;
    auto eager = Pattern::compile(source, &error);
    REQUIRE(eager);
    auto lazy = Pattern::parse(source, &error);
    REQUIRE(lazy);
    CHECK(eager->parse_agrees());
    CHECK(lazy->hole_names() == eager->hole_names());
  }
}

TEST_CASE("parse() leaves RE2 syntax to the build; hole syntax errors are its own", "[rules][lazy]") {
  std::string error;
  CHECK(Pattern::compile("a(b", &error) == nullptr);
  CHECK(error == "invalid RE2 pattern: missing ): a(b");
  // Without RE2 a bad regex is not seen: only a ruleset whose bytes compiled before is parsed.
  CHECK(Pattern::parse("a(b", &error) != nullptr);
  error.clear();
  CHECK(Pattern::parse("x${a:bogus}", &error) == nullptr);
  CHECK(error.rfind("unknown hole kind 'bogus'", 0) == 0);
  CHECK(Pattern::parse("${a}${a:parens}", &error) == nullptr);
  CHECK(error == "hole 'a' is defined twice");
}

}  // namespace
}  // namespace gc2cl
