// Rule loading: every error kind, compared as exact text (file:line:col, code, rule id, hint).
#include <catch2/catch.hpp>

#include "rules/rule_yaml.h"
#include "rules/ruleset.h"

namespace gc2cl {
namespace {

std::vector<std::string> load_errors(const std::string& rule_file_text,
                                     std::vector<std::string> phases = {"builtins", "math"}) {
  RulesetSpec spec;
  spec.phases = std::move(phases);
  std::vector<Diagnostic> errors;
  read_rule_file("r.yaml", rule_file_text, &spec.rules, &errors);
  RulesetLoadResult compiled = compile_ruleset(std::move(spec));
  errors.insert(errors.end(), compiled.errors.begin(), compiled.errors.end());
  std::vector<std::string> out;
  for (const Diagnostic& d : errors) out.push_back(format_diagnostic(d));
  return out;
}

const char* k_good_rule = R"(rules:
  - id: builtins/thread-idx
    phase: builtins
    scope: device
    status: supported
    description: d
    pattern: '\bthreadIdx\.${axis}'
    replace: 'get_local_id(${axis|dim})'
    maps: {dim: {x: "0"}}
)";

TEST_CASE("a well-formed rule loads without errors") {
  CHECK(load_errors(k_good_rule).empty());
}

TEST_CASE("a quoted string may span lines when it swallows no key") {
  const std::string yaml = std::string(k_good_rule) + "    note: 'one line,\n      and the next'\n";
  CHECK(load_errors(yaml).empty());
  const std::string escaped = std::string(k_good_rule) + "    note: \"a \\\" quote, \\n: and 'x' ''\"\n";
  CHECK(load_errors(escaped).empty());
}

TEST_CASE("each rule loading error is reported exactly") {
  struct Case {
    const char* name;
    std::string yaml;
    std::vector<std::string> expected;
  };
  const std::string head =
      "rules:\n  - id: builtins/x\n    phase: builtins\n    scope: device\n"
      "    status: supported\n    description: d\n";
  const std::vector<Case> cases = {
      {"yaml syntax",
       "rules:\n  - id: a/b\n    pattern: [unclosed\n",
       {"r.yaml:4:1: error[GC2CL-E002]: YAML syntax error: end of sequence flow not found"}},
      {"quoted string left open: names the swallowed key, not the keys it hid",
       head.substr(0, head.size() - 19) + "    description: \"unterminated\n    pattern: 'x'\n    replace: 'y'\n",
       {"r.yaml:6:18: error[GC2CL-E002]: YAML syntax error: quoted string not closed on its line; it runs "
        "on into 'pattern:' on line 7\n  hint: add the closing quote (a multi-line text wants a block scalar: |)"}},
      {"quoted string left open at the end of the file",
       head + "    pattern: 'x'\n    replace: 'y\n",
       {"r.yaml:8:14: error[GC2CL-E002]: YAML syntax error: quoted string not closed on its line; it runs "
        "on to the end of the file\n  hint: add the closing quote (a multi-line text wants a block scalar: |)"}},
      {"unknown key",
       head + "    pattern: 'x'\n    replace: 'y'\n    replce: 'z'\n",
       {"r.yaml:9:5: error[GC2CL-E003] rule builtins/x: unknown key 'replce'\n"
        "  hint: known keys: id, phase, scope, status, description, note, pattern, replace, maps, "
        "where, inside, sees, repeat, message, hint, severity, code, examples, untouched"}},
      {"invalid RE2",
       head + "    pattern: 'a(b'\n    replace: 'y'\n",
       {"r.yaml:7:5: error[GC2CL-E008] rule builtins/x: invalid RE2 pattern: missing ): a(b\n"
        "  hint: RE2 syntax: https://github.com/google/re2/wiki/Syntax; a group cannot span a "
        "structural hole"}},
      {"template names an undefined hole",
       head + "    pattern: 'f${a:parens}'\n    replace: 'g(${b})'\n",
       {"r.yaml:8:5: error[GC2CL-E010] rule builtins/x: template uses ${b}, which the pattern "
        "does not define\n  hint: pattern holes: a"}},
      {"template names an undefined map",
       head + "    pattern: 'f${a}'\n    replace: '${a|m}'\n",
       {"r.yaml:8:5: error[GC2CL-E010] rule builtins/x: template uses map 'm', which the rule "
        "does not define under 'maps:'"}},
      {"stray dollar",
       head + "    pattern: 'f'\n    replace: 'a$b'\n",
       {"r.yaml:8:5: error[GC2CL-E010] rule builtins/x: stray '$' at offset 1 of the template; "
        "write $$ for a dollar"}},
      {"undeclared phase",
       "rules:\n  - id: a/b\n    phase: nope\n    scope: all\n    status: partial\n"
       "    description: d\n    pattern: x\n    replace: y\n",
       {"r.yaml:3:5: error[GC2CL-E006] rule a/b: phase 'nope' is not declared in ruleset.yaml\n"
        "  hint: declared phases: builtins, math"}},
      {"bad scope, status and severity",
       "rules:\n  - id: a/b\n    phase: math\n    scope: gpu\n    status: done\n"
       "    description: d\n    pattern: x\n    message: m\n    severity: fatal\n",
       {"r.yaml:4:5: error[GC2CL-E005] rule a/b: invalid scope 'gpu'\n"
        "  hint: scope is host, device or all",
        "r.yaml:5:5: error[GC2CL-E005] rule a/b: invalid status 'done'\n"
        "  hint: status is supported, partial or unsupported",
        "r.yaml:9:5: error[GC2CL-E005] rule a/b: invalid severity 'fatal'\n"
        "  hint: severity is note, warning or error"}},
      {"bad id",
       "rules:\n  - id: ThreadIdx\n    phase: math\n    scope: all\n    status: partial\n"
       "    description: d\n    pattern: x\n    replace: y\n",
       {"r.yaml:2:5: error[GC2CL-E005] rule ThreadIdx: invalid rule id 'ThreadIdx'\n"
        "  hint: ids are area/kebab-case, e.g. builtins/thread-idx"}},
      {"report-only without message",
       head + "    pattern: 'x'\n",
       {"r.yaml:2:5: error[GC2CL-E011] rule builtins/x: rule has neither 'replace' nor 'message'\n"
        "  hint: a report-only rule needs a message; a rewrite rule needs replace"}},
      {"unknown hole kind",
       head + "    pattern: 'f${a:paren}'\n    replace: 'g'\n",
       {"r.yaml:7:5: error[GC2CL-E009] rule builtins/x: unknown hole kind 'paren' in '${a:paren}' "
        "(kinds: ident, number, type, parens, brackets, braces, angles, arg, args)"}},
      {"condition on an unknown hole",
       head + "    pattern: 'f${a}'\n    replace: 'g'\n    where: {b: {matches: 'x'}}\n",
       {"r.yaml:9:13: error[GC2CL-E011] rule builtins/x: condition on 'b', which the pattern does "
        "not define"}},
      {"missing keys",
       "rules:\n  - id: a/b\n    pattern: x\n    replace: y\n",
       {"r.yaml:2:5: error[GC2CL-E004] rule a/b: rule has no 'phase'",
        "r.yaml:2:5: error[GC2CL-E004] rule a/b: rule has no 'scope'",
        "r.yaml:2:5: error[GC2CL-E004] rule a/b: rule has no 'status'",
        "r.yaml:2:5: error[GC2CL-E004] rule a/b: rule has no 'description'"}},
      {"duplicate ids",
       std::string(k_good_rule) + std::string(k_good_rule).substr(7),
       {"r.yaml:10:5: error[GC2CL-E007] rule builtins/thread-idx: duplicate rule id, also defined "
        "at r.yaml:2\n  hint: rule ids are unique across the ruleset and --extra-rules folders"}},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::vector<std::string> actual = load_errors(c.yaml);
    CHECK(actual == c.expected);
  }
}

TEST_CASE("ruleset.yaml errors: unknown key and missing phases") {
  RulesetSpec spec;
  std::vector<Diagnostic> errors;
  read_ruleset_file("ruleset.yaml", "name: x\nphasez: [a]\n", &spec, &errors);
  std::vector<std::string> actual;
  for (const Diagnostic& d : errors) actual.push_back(format_diagnostic(d));
  CHECK(actual == std::vector<std::string>{
                      "ruleset.yaml:2:1: error[GC2CL-E003]: unknown key 'phasez' in ruleset.yaml\n"
                      "  hint: known keys: name, description, phases, rule_dirs, default_target, "
                      "leftovers",
                      "ruleset.yaml:1:1: error[GC2CL-E004]: ruleset.yaml declares no phases\n"
                      "  hint: add phases: [name, ...] in the order they apply"});
}

TEST_CASE("the fixture ruleset loads from disk, rules in path order") {
  RulesetLoadResult r = load_ruleset(GC2CL_SOURCE_ROOT "/engine/rules/testdata/mini", {});
  for (const Diagnostic& d : r.errors) INFO(format_diagnostic(d));
  REQUIRE(r.ok());
  std::vector<std::string> ids;
  for (const CompiledRule& rule : r.ruleset->rules) ids.push_back(rule.id());
  CHECK(ids == std::vector<std::string>{"cxx/static-cast", "builtins/thread-idx",
                                        "builtins/syncthreads", "host/cuda-memcpy",
                                        "report/cublas", "includes/cuda-runtime"});
  CHECK(r.ruleset->name == "mini");
  CHECK(r.ruleset->leftovers.back().id == "leftover/cublas");
}

TEST_CASE("an extra rules folder with a duplicate id names both files") {
  RulesetLoadResult r = load_ruleset(GC2CL_SOURCE_ROOT "/engine/rules/testdata/mini",
                                     {GC2CL_SOURCE_ROOT "/engine/rules/testdata/extra-dup"});
  REQUIRE(r.errors.size() == 1);
  CHECK(format_diagnostic(r.errors[0]) ==
        GC2CL_SOURCE_ROOT "/engine/rules/testdata/extra-dup/dup.yaml:2:5: error[GC2CL-E007] rule "
        "builtins/thread-idx: duplicate rule id, also defined at " GC2CL_SOURCE_ROOT
        "/engine/rules/testdata/mini/rules/builtins/thread-idx.yaml:2\n"
        "  hint: rule ids are unique across the ruleset and --extra-rules folders");
}

}  // namespace
}  // namespace gc2cl
