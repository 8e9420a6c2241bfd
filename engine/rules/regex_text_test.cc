// Reading RE2 text without RE2: the literals a match must hold, conservative when unsure.
#include <catch2/catch.hpp>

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

}  // namespace
}  // namespace gc2cl
