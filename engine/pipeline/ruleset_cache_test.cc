// The parsed-ruleset cache: the binary form gives back what the YAML gave, a cached load compiles
// to the same ruleset, a changed rule file is read again, a ruleset with errors is never cached.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pipeline/ruleset_cache.h"
#include "pipeline/scoped_cache_dir_for_test.h"
#include "pipeline/translate.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

// What a ruleset's rules are, in a comparable form.
std::string listing(const Ruleset& rs) {
  std::string out = rs.name + "|" + rs.default_target + "\n";
  for (const CompiledRule& r : rs.rules) {
    out += r.id() + "\t" + r.spec.pattern + "\t" + r.spec.replace + "\t" + std::to_string(r.phase_index) + "\t" +
           std::to_string(r.spec.examples.size()) + "\t" + r.spec.where_rule.file + ":" +
           std::to_string(r.spec.where_rule.line) + "\n";
  }
  for (const Leftover& lo : rs.leftovers) out += lo.id + "\n";
  return out;
}

TEST_CASE("the built-in ruleset survives the binary form", "[rules][cache]") {
  const RulesetReadResult read = read_ruleset_spec(builtin_ruleset_dir(), {});
  REQUIRE(read.errors.empty());
  const std::string bytes = encode_ruleset_spec(read.spec);
  RulesetSpec back;
  REQUIRE(decode_ruleset_spec(bytes, &back));
  CHECK(encode_ruleset_spec(back) == bytes);
  CHECK(back.rules.size() == read.spec.rules.size());
  // Truncated or foreign bytes are refused, not half-read.
  RulesetSpec bad;
  CHECK_FALSE(decode_ruleset_spec(bytes.substr(0, bytes.size() / 2), &bad));
  CHECK_FALSE(decode_ruleset_spec("not a ruleset", &bad));
}

TEST_CASE("a cached load compiles to the ruleset the YAML gives", "[rules][cache]") {
  ScopedCacheDir cache;
  const RulesetLoadResult direct = load_ruleset(builtin_ruleset_dir(), {});
  REQUIRE(direct.ok());
  const RulesetLoadResult first = load_ruleset_cached(builtin_ruleset_dir(), {}, true);  // writes it
  REQUIRE(first.ok());
  CHECK(cache.entries() == 1);
  const RulesetLoadResult second = load_ruleset_cached(builtin_ruleset_dir(), {}, true);  // reads it
  REQUIRE(second.ok());
  CHECK(listing(*first.ruleset) == listing(*direct.ruleset));
  CHECK(listing(*second.ruleset) == listing(*direct.ruleset));
}

TEST_CASE("a changed rule file is read again; a ruleset with errors is not cached", "[rules][cache]") {
  ScopedCacheDir cache;
  const fs::path rs = cache.dir().parent_path() / ("gc2cl-cache-ruleset-" + std::to_string(getpid()));
  fs::remove_all(rs);
  fs::create_directories(rs / "rules");
  std::ofstream(rs / "ruleset.yaml") << "name: t\ndescription: d\nphases: [main]\nrule_dirs: [rules]\n";
  auto write_rule = [&](const std::string& replace) {
    std::ofstream(rs / "rules" / "r.yaml")
        << "rules:\n  - id: t/r\n    phase: main\n    scope: all\n    status: supported\n    description: d\n"
        << "    pattern: 'foo'\n    replace: '" << replace
        << "'\n    examples:\n      - input: 'foo'\n        expect: '" << replace << "'\n";
  };
  write_rule("bar");
  RulesetLoadResult a = load_ruleset_cached(rs.string(), {}, true);
  for (const Diagnostic& d : a.errors) UNSCOPED_INFO(format_diagnostic(d));
  REQUIRE(a.ok());
  CHECK(a.ruleset->rules.at(0).spec.replace == "bar");
  write_rule("baz");
  RulesetLoadResult b = load_ruleset_cached(rs.string(), {}, true);
  REQUIRE(b.ok());
  CHECK(b.ruleset->rules.at(0).spec.replace == "baz");
  CHECK(cache.entries() == 2);
  std::ofstream(rs / "rules" / "r.yaml") << "rules:\n  - id: t/r\n    phase: [\n";  // a YAML error
  RulesetLoadResult c = load_ruleset_cached(rs.string(), {}, true);
  CHECK_FALSE(c.ok());
  CHECK_FALSE(c.errors.empty());
  CHECK(cache.entries() == 2);
  fs::remove_all(rs);
}

}  // namespace
}  // namespace gc2cl
