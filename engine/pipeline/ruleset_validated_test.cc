// The validated-ruleset marker: a first load builds every RE2 and vouches for the bytes; a later
// load of the same bytes builds them on first use; changed bytes are checked in full again, so a
// bad regex is an error at load (file:line, rule id) whether or not a marker is in the folder.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pipeline/ruleset_cache.h"
#include "pipeline/translate.h"
#include "rules/examples.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

// GC2CL_CACHE_DIR at a fresh folder, and a ruleset folder beside it, for one test.
class Scratch {
 public:
  Scratch() : m_root(fs::temp_directory_path() / ("gc2cl-validated-test-" + std::to_string(getpid()))) {
    fs::remove_all(m_root);
    fs::create_directories(ruleset() / "rules");
    setenv("GC2CL_CACHE_DIR", cache().c_str(), 1);
    unsetenv("GC2CL_LAZY_RULES");
    std::ofstream(ruleset() / "ruleset.yaml") << "name: t\ndescription: d\nphases: [main]\nrule_dirs: [rules]\n";
  }
  ~Scratch() {
    unsetenv("GC2CL_CACHE_DIR");
    unsetenv("GC2CL_LAZY_RULES");
    fs::remove_all(m_root);
  }
  fs::path cache() const { return m_root / "cache"; }
  fs::path ruleset() const { return m_root / "ruleset"; }
  void write_rule(const std::string& pattern) const {
    std::ofstream(ruleset() / "rules" / "r.yaml")
        << "rules:\n  - id: t/r\n    phase: main\n    scope: all\n    status: supported\n    description: d\n"
        << "    pattern: '" << pattern << "'\n    replace: 'bar(${a})'\n    where: {a: {not_matches: 'no'}}\n"
        << "    examples:\n      - input: 'foo(x)'\n        expect: 'bar(x)'\n";
  }
  std::size_t markers() const {
    std::size_t n = 0;
    std::error_code ec;
    for (auto it = fs::directory_iterator(cache(), ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
      n += it->path().filename().string().rfind("ruleset-valid-", 0) == 0;
    }
    return n;
  }
  RulesetLoadResult load() const { return load_ruleset_cached(ruleset().string(), {}, true); }

 private:
  fs::path m_root;
};

bool built(const RulesetLoadResult& r) { return r.ruleset->rules.at(0).pattern->regexes_built(); }

TEST_CASE("a first load builds every RE2 and vouches; the next builds them on first use", "[rules][lazy]") {
  Scratch s;
  s.write_rule("\\bfoo\\s*\\(${a:args}\\)");
  const RulesetLoadResult first = s.load();
  REQUIRE(first.ok());
  CHECK(built(first));
  CHECK(s.markers() == 1);
  const RulesetLoadResult second = s.load();
  REQUIRE(second.ok());
  CHECK_FALSE(built(second));
  CHECK(s.markers() == 1);
  // The examples run as they do eagerly, and build the pattern and its condition on the way.
  CHECK(run_rule_examples(*second.ruleset).ok());
  CHECK(built(second));
  CHECK(second.ruleset->rules.at(0).conditions.at(0).not_matches->built());
}

TEST_CASE("a bad regex is an error at load, with file:line and rule id, marker or not", "[rules][lazy]") {
  Scratch s;
  s.write_rule("\\bfoo\\s*\\(${a:args}\\)");
  REQUIRE(s.load().ok());
  REQUIRE(s.load().ok());  // the marker for these bytes is there
  REQUIRE(s.markers() == 1);
  s.write_rule("\\bfoo\\s*(bar${a:args}\\)");  // changed bytes: not vouched for
  for (int run = 0; run < 2; ++run) {
    const RulesetLoadResult bad = s.load();
    REQUIRE_FALSE(bad.ok());
    REQUIRE(bad.errors.size() == 1);
    const std::string text = format_diagnostic(bad.errors[0]);
    CHECK(text.find((s.ruleset() / "rules" / "r.yaml").string() + ":7:5: error[GC2CL-E008] rule t/r: invalid RE2 pattern: missing ): ") == 0);
    CHECK(s.markers() == 1);  // a failed load vouches for nothing
  }
}

TEST_CASE("a bad condition regex is an error at load after the pattern was vouched for", "[rules][lazy]") {
  Scratch s;
  s.write_rule("\\bfoo\\s*\\(${a:args}\\)");
  REQUIRE(s.load().ok());
  REQUIRE(s.load().ok());
  // The same pattern, a condition that does not compile: the file's bytes changed.
  std::ofstream(s.ruleset() / "rules" / "r.yaml")
      << "rules:\n  - id: t/r\n    phase: main\n    scope: all\n    status: supported\n    description: d\n"
      << "    pattern: '\\bfoo\\s*\\(${a:args}\\)'\n    replace: 'bar(${a})'\n    where: {a: {not_matches: 'n(o'}}\n";
  const RulesetLoadResult bad = s.load();
  REQUIRE_FALSE(bad.ok());
  REQUIRE(bad.errors.size() == 1);
  CHECK(format_diagnostic(bad.errors[0]).find("invalid RE2 pattern in condition on 'a'") != std::string::npos);
}

TEST_CASE("GC2CL_LAZY_RULES=0 builds every RE2 at load and writes no marker", "[rules][lazy]") {
  Scratch s;
  setenv("GC2CL_LAZY_RULES", "0", 1);
  s.write_rule("\\bfoo\\s*\\(${a:args}\\)");
  for (int run = 0; run < 2; ++run) {
    const RulesetLoadResult r = s.load();
    REQUIRE(r.ok());
    CHECK(built(r));
  }
  CHECK(s.markers() == 0);
}

TEST_CASE("the built-in ruleset loaded on first use passes its rule examples", "[rules][lazy]") {
  Scratch s;
  const std::string dir = builtin_ruleset_dir();
  REQUIRE(load_ruleset_cached(dir, {}, true).ok());  // vouches
  const RulesetLoadResult lazy = load_ruleset_cached(dir, {}, true);
  REQUIRE(lazy.ok());
  std::size_t built_at_load = 0;
  for (const CompiledRule& rule : lazy.ruleset->rules) built_at_load += rule.pattern->regexes_built();
  CHECK(built_at_load == 0);
  const ExampleRun run = run_rule_examples(*lazy.ruleset);
  for (const Diagnostic& d : run.failures) UNSCOPED_INFO(format_diagnostic(d));
  CHECK(run.ok());
}

}  // namespace
}  // namespace gc2cl
