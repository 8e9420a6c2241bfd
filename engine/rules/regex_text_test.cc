// Reading RE2 text without RE2: the literals a match must hold, conservative when unsure.
#include <catch2/catch.hpp>

#include <re2/re2.h>

#include "rules/regex_text.h"

namespace gc2cl {
namespace {

using Set = std::vector<std::string>;

TEST_CASE("literal alternatives: an alternation's words, the groups that must match", "[rules][lazy]") {
  CHECK(literal_alternatives("\\b(?P<f>atomicAdd|atomicSub)\\s*\\(") == Set{"atomicAdd", "atomicSub"});
  CHECK(literal_alternatives("\\b(?P<f>__shfl\\w*)\\s*\\(") == Set{"__shfl"});
  CHECK(literal_alternatives("cublas[A-Z]\\w*|getCublasGlobalHandle") == Set{"cublas", "getCublasGlobalHandle"});
  CHECK(literal_alternatives("\\b(?:(?P<u>unsigned)\\s+)?long\\s+long") == Set{"long"});  // optional group
  CHECK(literal_alternatives("(?:ab|cd)*xyz") == Set{"xyz"});
  CHECK(literal_alternatives("(?:abc|[a-z]+)").empty());  // a branch without a literal
  CHECK(literal_alternatives("[(|]abc|def") == Set{"abc", "def"});  // '|' in a class is no branch
}

TEST_CASE("named groups and case folding", "[rules][lazy]") {
  CHECK(named_groups("(?P<a>x)(y)(?<b>z)") == Set{"a", "b"});
  CHECK(named_groups("[(?P<a>]\\(?P<b>x\\)").empty());
  CHECK(folds_case("(?i)abc"));
  CHECK(folds_case("x(?mi:abc)"));
  CHECK_FALSE(folds_case("(?m)^abc"));
  CHECK_FALSE(folds_case("(?P<i>abc)"));
}

TEST_CASE("group names stripped: RE2 numbers the groups as before, the names are RE2's", "[rules][lazy]") {
  const char* sources[] = {
      "\\b(?P<f>atomicAdd|atomicSub)\\s*\\(",
      "(a)(?P<x>b)(?:c)(?i:d)(?P<y>e(f))",
      "\\[(?P<a>\\w+)\\]\\Q(?P<b>\\E(c)",  // \Q..\E and classes hold no groups
      "[(?P<x>](?P<y>z)",
      "[]a(?P<q>](?P<r>b)",
      "\\((?P<n1>[0-9]+)\\)",
      "(?m)^(?P<ind>[ \\t]*)x",
  };
  for (const char* source : sources) {
    INFO(source);
    const RE2 named(source);
    REQUIRE(named.ok());
    std::string out;
    std::vector<std::string> names;
    REQUIRE(strip_group_names(source, &out, &names));
    const RE2 plain(out);
    REQUIRE(plain.ok());
    CHECK(plain.CapturingGroupNames().empty());
    CHECK(plain.NumberOfCapturingGroups() == named.NumberOfCapturingGroups());
    REQUIRE(names.size() == static_cast<std::size_t>(named.NumberOfCapturingGroups()));
    for (std::size_t g = 0; g < names.size(); ++g) {
      const auto it = named.CapturingGroupNames().find(static_cast<int>(g + 1));
      CHECK(names[g] == (it == named.CapturingGroupNames().end() ? "" : it->second));
    }
    // The same matches, group by group.
    const std::string text = "x atomicSub ( abcdef [w] (12) \t x";
    std::vector<re2::StringPiece> a(names.size() + 1), b(names.size() + 1);
    const bool ma = named.Match(text, 0, text.size(), RE2::UNANCHORED, a.data(), static_cast<int>(a.size()));
    const bool mb = plain.Match(text, 0, text.size(), RE2::UNANCHORED, b.data(), static_cast<int>(b.size()));
    CHECK(ma == mb);
    for (std::size_t g = 0; ma && g < a.size(); ++g) CHECK(a[g] == b[g]);
  }
}

TEST_CASE("group names stay where RE2 should judge them", "[rules][lazy]") {
  std::string out;
  std::vector<std::string> names;
  CHECK_FALSE(strip_group_names("(?P<a>x)(?P<a>y)", &out, &names));  // RE2 reports the duplicate
  CHECK_FALSE(strip_group_names("(?P<a-b>x)", &out, &names));
  CHECK_FALSE(strip_group_names("(?P<>x)", &out, &names));
  CHECK_FALSE(strip_group_names("(?P<abc", &out, &names));
  CHECK_FALSE(strip_group_names("(?<a>x)", &out, &names));
  CHECK(strip_group_names("no groups", &out, &names));
  CHECK(out == "no groups");
  CHECK(names.empty());
}

}  // namespace
}  // namespace gc2cl
