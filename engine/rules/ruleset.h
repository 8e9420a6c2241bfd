// Ruleset: the second loading phase. RulesetSpec (plain data from YAML) is checked and compiled
// into rules ready to apply: RE2 patterns ok(), template holes and maps defined, phases declared,
// ids unique, enum values valid. All errors are collected; a ruleset with errors is not usable.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <re2/re2.h>

#include "diagnostic.h"
#include "rules/lazy_regex.h"
#include "rules/pattern.h"
#include "rules/rule_spec.h"
#include "rules/template.h"

namespace gc2cl {

enum class Scope { Host, Device, All };
enum class Inside { Any, Kernel, DeviceFunction, HostFunction };

// Which byte kinds a rule's pattern sees (bit set).
enum SeesBits : unsigned {
  k_sees_code = 1u,
  k_sees_preprocessor = 2u,
  k_sees_comments = 4u,
  k_sees_strings = 8u,
};

struct Condition {
  std::string hole;
  std::unique_ptr<LazyRegex> matches;      // nullptr = none
  std::unique_ptr<LazyRegex> not_matches;  // nullptr = none
};

// When a ruleset's RE2s (patterns, conditions) are built. Now: every one when it loads, so that
// a bad regex is an error there (file:line, rule id). OnFirstUse: holes, literals and every other
// check still at load, each RE2 only when a document needs it; only for a ruleset whose exact
// bytes built Now before (pipeline/ruleset_validated.h).
enum class RegexBuild { Now, OnFirstUse };

struct CompiledRule {
  RuleSpec spec;               // the data it came from (id, description, examples, maps, ...)
  int phase_index = 0;
  Scope scope = Scope::All;
  Inside inside = Inside::Any;
  unsigned sees = k_sees_code;
  Severity severity = Severity::Warning;
  std::string code;            // diagnostic code for report-only rules
  bool report_only = false;
  std::unique_ptr<Pattern> pattern;
  Template replacement;
  std::vector<Condition> conditions;

  const std::string& id() const { return spec.id; }
  bool applies_to(Scope document) const { return scope == Scope::All || scope == document; }
};

struct Leftover {
  std::string id;
  Scope scope = Scope::Device;
  std::unique_ptr<Pattern> pattern;
  std::string message;
  std::string hint;
  std::string code;
  Severity severity = Severity::Warning;
};

struct Ruleset {
  std::string dir;
  std::string name;
  std::string description;
  std::string default_target;
  std::vector<std::string> phases;
  std::vector<CompiledRule> rules;   // grouped by nothing: load order (file path, then position)
  std::vector<Leftover> leftovers;   // built-in ones first, then the ruleset's
};

struct RulesetLoadResult {
  std::unique_ptr<Ruleset> ruleset;  // null when there are errors
  std::vector<Diagnostic> errors;
  // RegexBuild::Now: whether every pattern's holes read without RE2 are those RE2 found
  // (Pattern::parse_agrees), i.e. whether OnFirstUse would load this ruleset the same.
  bool parse_agrees = true;
  bool ok() const { return ruleset != nullptr && errors.empty(); }
};

// Both phases: read the YAML under `ruleset_dir` (+ extra rule folders) and compile it.
RulesetLoadResult load_ruleset(const std::string& ruleset_dir,
                               const std::vector<std::string>& extra_rule_dirs);
// Second phase alone (tests build specs by hand or from YAML text).
RulesetLoadResult compile_ruleset(RulesetSpec spec, RegexBuild build = RegexBuild::Now);

// The built-in leftover checks (rulesets/README.md, "Leftover scan"), compiled.
std::vector<Leftover> builtin_leftovers(RegexBuild build = RegexBuild::Now);

const char* scope_name(Scope scope);

}  // namespace gc2cl
