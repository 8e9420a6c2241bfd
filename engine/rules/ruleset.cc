// Second loading phase: checks and compiles RuleSpecs. Every check reports a Diagnostic located at
// the offending key (file:line:col) and naming the rule id.
#include "rules/ruleset.h"

#include <map>

#include "rules/error_codes.h"
#include "rules/rule_yaml.h"

namespace gc2cl {
namespace {


SpecLocation key_location(const RuleSpec& rule, const std::string& key) {
  auto it = rule.key_locations.find(key);
  return it != rule.key_locations.end() ? it->second : rule.where_rule;
}

bool valid_rule_id(const std::string& id) {
  static const RE2 re("[a-z0-9]+(?:-[a-z0-9]+)*(?:/[a-z0-9]+(?:-[a-z0-9]+)*)+");
  return RE2::FullMatch(id, re);
}

bool parse_scope(const std::string& s, Scope* out) {
  if (s == "host") *out = Scope::Host;
  else if (s == "device") *out = Scope::Device;
  else if (s == "all") *out = Scope::All;
  else return false;
  return true;
}

bool parse_severity(const std::string& s, Severity* out) {
  if (s.empty() || s == "warning") *out = Severity::Warning;
  else if (s == "note") *out = Severity::Note;
  else if (s == "error") *out = Severity::Error;
  else return false;
  return true;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += ", ";
    out += items[i];
  }
  return out;
}

std::unique_ptr<LazyRegex> compile_condition(const std::string& re, RegexBuild build,
                                             std::string* error) {
  if (re.empty()) return nullptr;
  return build == RegexBuild::Now ? LazyRegex::compile(re, error) : LazyRegex::later(re);
}

// `*parse_agrees` is cleared when a pattern's holes read without RE2 differ from RE2's.
void compile_pattern(const std::string& source, const SpecLocation& where, const std::string& id,
                     RegexBuild build, std::unique_ptr<Pattern>* out,
                     std::vector<Diagnostic>* errors, bool* parse_agrees) {
  std::string error;
  *out = build == RegexBuild::Now ? Pattern::compile(source, &error) : Pattern::parse(source, &error);
  if (*out) {
    if (!(*out)->parse_agrees()) *parse_agrees = false;
    return;
  }
  const bool re2_error = error.rfind("invalid RE2 pattern", 0) == 0;
  errors->push_back(error_at(where, re2_error ? codes::k_bad_regex : codes::k_bad_hole, id, error,
                             re2_error ? "RE2 syntax: https://github.com/google/re2/wiki/Syntax; "
                                         "a group cannot span a structural hole"
                                       : ""));
}

void compile_rule(RuleSpec spec, const std::map<std::string, int>& phase_index,
                  const std::vector<std::string>& phases, RegexBuild build,
                  std::vector<CompiledRule>* out, std::vector<Diagnostic>* errors,
                  bool* parse_agrees) {
  const std::size_t errors_before = errors->size();
  CompiledRule rule;
  const std::string& id = spec.id;
  auto missing = [&](const char* key) {
    errors->push_back(error_at(spec.where_rule, codes::k_bad_shape, id,
                               std::string("rule has no '") + key + "'"));
  };
  if (id.empty()) {
    missing("id");
  } else if (!valid_rule_id(id)) {
    errors->push_back(error_at(key_location(spec, "id"), codes::k_bad_value, id,
                               "invalid rule id '" + id + "'",
                               "ids are area/kebab-case, e.g. builtins/thread-idx"));
  }
  if (spec.phase.empty()) {
    missing("phase");
  } else {
    auto it = phase_index.find(spec.phase);
    if (it == phase_index.end()) {
      errors->push_back(error_at(key_location(spec, "phase"), codes::k_undeclared_phase, id,
                                 "phase '" + spec.phase + "' is not declared in ruleset.yaml",
                                 "declared phases: " + joined(phases)));
    } else {
      rule.phase_index = it->second;
    }
  }
  if (spec.scope.empty()) {
    missing("scope");
  } else if (!parse_scope(spec.scope, &rule.scope)) {
    errors->push_back(error_at(key_location(spec, "scope"), codes::k_bad_value, id,
                               "invalid scope '" + spec.scope + "'", "scope is host, device or all"));
  }
  if (spec.status.empty()) {
    missing("status");
  } else if (spec.status != "supported" && spec.status != "partial" &&
             spec.status != "unsupported") {
    errors->push_back(error_at(key_location(spec, "status"), codes::k_bad_value, id,
                               "invalid status '" + spec.status + "'",
                               "status is supported, partial or unsupported"));
  }
  if (spec.description.empty()) missing("description");
  if (!parse_severity(spec.severity, &rule.severity)) {
    errors->push_back(error_at(key_location(spec, "severity"), codes::k_bad_value, id,
                               "invalid severity '" + spec.severity + "'",
                               "severity is note, warning or error"));
  }
  if (spec.inside == "any") rule.inside = Inside::Any;
  else if (spec.inside == "kernel") rule.inside = Inside::Kernel;
  else if (spec.inside == "device_function") rule.inside = Inside::DeviceFunction;
  else if (spec.inside == "host_function") rule.inside = Inside::HostFunction;
  else {
    errors->push_back(error_at(key_location(spec, "inside"), codes::k_bad_value, id,
                               "invalid inside '" + spec.inside + "'",
                               "inside is kernel, device_function, host_function or any"));
  }
  if (!spec.sees.empty()) {
    rule.sees = 0;
    for (const std::string& s : spec.sees) {
      if (s == "code") rule.sees |= k_sees_code;
      else if (s == "preprocessor") rule.sees |= k_sees_preprocessor;
      else if (s == "comments") rule.sees |= k_sees_comments;
      else if (s == "strings") rule.sees |= k_sees_strings;
      else {
        errors->push_back(error_at(key_location(spec, "sees"), codes::k_bad_value, id,
                                   "invalid sees entry '" + s + "'",
                                   "sees lists code, preprocessor, comments, strings"));
      }
    }
  }
  rule.code = spec.code.empty() ? codes::k_report_rule_default : spec.code;
  if (spec.pattern.empty()) {
    missing("pattern");
  } else {
    compile_pattern(spec.pattern, key_location(spec, "pattern"), id, build, &rule.pattern, errors,
                    parse_agrees);
  }
  rule.report_only = !spec.has_replace;
  if (rule.report_only && spec.message.empty()) {
    errors->push_back(error_at(spec.where_rule, codes::k_report_without_message, id,
                               "rule has neither 'replace' nor 'message'",
                               "a report-only rule needs a message; a rewrite rule needs replace"));
  }
  if (spec.has_replace) {
    std::string error;
    const SpecLocation where = key_location(spec, "replace");
    if (!rule.replacement.parse(spec.replace, &error)) {
      errors->push_back(error_at(where, codes::k_bad_template, id, error));
    } else if (rule.pattern) {
      for (const Template::Part& part : rule.replacement.parts()) {
        if (!part.is_hole) continue;
        if (!rule.pattern->has_hole(part.text)) {
          errors->push_back(error_at(
              where, codes::k_bad_template, id,
              "template uses ${" + part.text + "}, which the pattern does not define",
              rule.pattern->hole_names().empty()
                  ? "the pattern has no holes"
                  : "pattern holes: " + joined(rule.pattern->hole_names())));
        }
        if (!part.map.empty() && spec.maps.count(part.map) == 0) {
          errors->push_back(error_at(where, codes::k_bad_template, id,
                                     "template uses map '" + part.map +
                                         "', which the rule does not define under 'maps:'"));
        }
      }
    }
  }
  for (const ConditionSpec& c : spec.where) {
    if (rule.pattern && !rule.pattern->has_hole(c.hole)) {
      errors->push_back(error_at(c.where, codes::k_report_without_message, id,
                                 "condition on '" + c.hole + "', which the pattern does not define"));
      continue;
    }
    Condition cond;
    cond.hole = c.hole;
    std::string error;
    cond.matches = compile_condition(c.matches, build, &error);
    if (error.empty()) cond.not_matches = compile_condition(c.not_matches, build, &error);
    if (!error.empty()) {
      errors->push_back(error_at(c.where, codes::k_bad_regex, id,
                                 "invalid RE2 pattern in condition on '" + c.hole + "': " + error));
      continue;
    }
    rule.conditions.push_back(std::move(cond));
  }
  if (errors->size() != errors_before) return;
  rule.spec = std::move(spec);
  out->push_back(std::move(rule));
}

struct BuiltinLeftover {
  const char* id;
  Scope scope;
  const char* pattern;
  const char* message;
};

const BuiltinLeftover k_builtin_leftovers[] = {
    {"leftover/global-qualifier", Scope::All, "\\b__global__\\b", "'__global__' left"},
    {"leftover/device-qualifier", Scope::All, "\\b__device__\\b", "'__device__' left"},
    {"leftover/host-qualifier", Scope::Device, "\\b__host__\\b", "'__host__' left"},
    {"leftover/shared", Scope::All, "\\b__shared__\\b", "'__shared__' left"},
    {"leftover/constant", Scope::Device, "\\b__constant__\\b", "'__constant__' left"},
    {"leftover/launch-bounds", Scope::Device, "\\b__launch_bounds__\\b",
     "'__launch_bounds__' left"},
    {"leftover/launch", Scope::All, "<<<", "kernel launch '<<<' left"},
    {"leftover/launch-end", Scope::Device, ">>>", "kernel launch '>>>' left"},
    {"leftover/threadIdx", Scope::Device, "\\bthreadIdx\\b", "CUDA builtin 'threadIdx' left"},
    {"leftover/blockIdx", Scope::Device, "\\bblockIdx\\b", "CUDA builtin 'blockIdx' left"},
    {"leftover/blockDim", Scope::Device, "\\bblockDim\\b", "CUDA builtin 'blockDim' left"},
    {"leftover/gridDim", Scope::Device, "\\bgridDim\\b", "CUDA builtin 'gridDim' left"},
    {"leftover/warpSize", Scope::Device, "\\bwarpSize\\b", "CUDA builtin 'warpSize' left"},
    {"leftover/syncthreads", Scope::All, "\\b__syncthreads\\b", "'__syncthreads' left"},
    {"leftover/cuda-api", Scope::Device, "\\bcuda[A-Z]\\w*", "CUDA API name left"},
    {"leftover/shfl", Scope::Device, "\\b__shfl\\w*", "warp shuffle left"},
    {"leftover/ballot", Scope::Device, "\\b__ballot_sync\\b", "'__ballot_sync' left"},
    {"leftover/popc", Scope::Device, "\\b__popc\\w*", "'__popc' left"},
    {"leftover/atomic", Scope::Device, "\\batomic[A-Z]\\w*", "CUDA atomic left"},
    {"leftover/cxx-cast", Scope::Device, "\\b(?:static|reinterpret|const)_cast\\b",
     "C++ cast left in OpenCL C"},
    {"leftover/cudart-constant", Scope::Device, "\\bCUDART_\\w+", "CUDART constant left"},
    {"leftover/bit-cast", Scope::Device, "\\b__(?:float|int|uint|double|longlong)_as_\\w+",
     "CUDA bit-cast intrinsic left"},
};

bool compile_leftover(const std::string& id, Scope scope, const std::string& pattern,
                      std::string message, RegexBuild build, Leftover* out, std::string* error) {
  out->id = id;
  out->scope = scope;
  out->pattern = build == RegexBuild::Now ? Pattern::compile(pattern, error)
                                          : Pattern::parse(pattern, error);
  out->message = std::move(message);
  return out->pattern != nullptr;
}

}  // namespace

const char* scope_name(Scope scope) {
  switch (scope) {
    case Scope::Host: return "host";
    case Scope::Device: return "device";
    case Scope::All: return "all";
  }
  return "all";
}

std::vector<Leftover> builtin_leftovers(RegexBuild build) {
  std::vector<Leftover> out;
  for (const BuiltinLeftover& b : k_builtin_leftovers) {
    Leftover lo;
    std::string error;
    compile_leftover(b.id, b.scope, b.pattern, b.message, build, &lo, &error);
    lo.hint = "no rule translated this; see rulesets/README.md, \"Leftover scan\"";
    out.push_back(std::move(lo));
  }
  return out;
}

RulesetLoadResult compile_ruleset(RulesetSpec spec, RegexBuild build) {
  RulesetLoadResult result;
  auto ruleset = std::make_unique<Ruleset>();
  ruleset->dir = spec.dir;
  ruleset->name = spec.name;
  ruleset->description = spec.description;
  ruleset->default_target = spec.default_target;
  ruleset->phases = spec.phases;
  std::map<std::string, int> phase_index;
  for (std::size_t i = 0; i < spec.phases.size(); ++i) {
    if (!phase_index.emplace(spec.phases[i], static_cast<int>(i)).second) {
      result.errors.push_back(error_at(spec.where_phases, codes::k_bad_value, "",
                                       "phase '" + spec.phases[i] + "' is declared twice"));
    }
  }
  std::map<std::string, SpecLocation> seen_ids;
  for (RuleSpec& rule : spec.rules) {
    if (!rule.id.empty()) {
      auto [it, inserted] = seen_ids.emplace(rule.id, rule.where_rule);
      if (!inserted) {
        const SpecLocation& first = it->second;
        result.errors.push_back(error_at(
            key_location(rule, "id"), codes::k_duplicate_id, rule.id,
            "duplicate rule id, also defined at " + first.file + ":" + std::to_string(first.line),
            "rule ids are unique across the ruleset and --extra-rules folders"));
        continue;
      }
    }
    compile_rule(std::move(rule), phase_index, spec.phases, build, &ruleset->rules, &result.errors,
                 &result.parse_agrees);
  }
  ruleset->leftovers = builtin_leftovers(build);
  for (const LeftoverSpec& lo : spec.leftovers) {
    const std::size_t before = result.errors.size();
    auto loc = [&](const char* key) {
      auto it = lo.key_locations.find(key);
      return it != lo.key_locations.end() ? it->second : lo.where;
    };
    Leftover compiled;
    Scope scope = Scope::Device;
    if (lo.id.empty() || !valid_rule_id(lo.id)) {
      result.errors.push_back(error_at(loc("id"), codes::k_bad_value, lo.id,
                                       "leftover needs an area/kebab-case 'id'"));
    }
    if (!parse_scope(lo.scope, &scope)) {
      result.errors.push_back(error_at(loc("scope"), codes::k_bad_value, lo.id,
                                       "invalid scope '" + lo.scope + "'",
                                       "scope is host, device or all"));
    }
    if (lo.message.empty()) {
      result.errors.push_back(error_at(lo.where, codes::k_bad_shape, lo.id,
                                       "leftover has no 'message'"));
    }
    if (!parse_severity(lo.severity, &compiled.severity)) {
      result.errors.push_back(error_at(loc("severity"), codes::k_bad_value, lo.id,
                                       "invalid severity '" + lo.severity + "'",
                                       "severity is note, warning or error"));
    }
    if (lo.pattern.empty()) {
      result.errors.push_back(error_at(lo.where, codes::k_bad_shape, lo.id,
                                       "leftover has no 'pattern'"));
    } else {
      compile_pattern(lo.pattern, loc("pattern"), lo.id, build, &compiled.pattern, &result.errors,
                      &result.parse_agrees);
    }
    if (result.errors.size() != before) continue;
    compiled.id = lo.id;
    compiled.scope = scope;
    compiled.message = lo.message;
    compiled.hint = lo.hint;
    compiled.code = lo.code;
    ruleset->leftovers.push_back(std::move(compiled));
  }
  if (result.errors.empty()) result.ruleset = std::move(ruleset);
  return result;
}

RulesetLoadResult load_ruleset(const std::string& ruleset_dir,
                               const std::vector<std::string>& extra_rule_dirs) {
  RulesetReadResult read = read_ruleset_spec(ruleset_dir, extra_rule_dirs);
  RulesetLoadResult result = compile_ruleset(std::move(read.spec));
  if (!read.errors.empty()) {
    read.errors.insert(read.errors.end(), result.errors.begin(), result.errors.end());
    result.errors = std::move(read.errors);
    result.ruleset.reset();
  }
  return result;
}

}  // namespace gc2cl
