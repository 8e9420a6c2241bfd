// `gc2cl rules explain ID` and `gc2cl rules new AREA/NAME`: what a rule does, and a new rule file
// that loads and passes `rules test` as generated.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pipeline/out_dir.h"
#include "pipeline/translate.h"
#include "rules/error_codes.h"
#include "rules/examples.h"
#include "rules/rule_yaml.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

Diagnostic error_at(const char* code, std::string file, std::string message, std::string hint = {}) {
  Diagnostic d;
  d.code = code;
  d.file = std::move(file);
  d.message = std::move(message);
  d.hint = std::move(hint);
  return d;
}

CommandResult failed(CommandResult r, int exit_code) {
  r.exit_code = exit_code;
  return r;
}

std::string ruleset_dir_of(const RulesetChoice& rules) {
  return rules.ruleset_dir.empty() ? builtin_ruleset_dir() : rules.ruleset_dir;
}

// The holes of a pattern in order: ${name:kind} / ${name} (ident) / (?P<name>...).
std::vector<std::pair<std::string, std::string>> holes_of(const std::string& pattern) {
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i + 1 < pattern.size(); ++i) {
    if (pattern[i] == '\\') {
      ++i;
      continue;
    }
    if (pattern[i] == '$' && pattern[i + 1] == '{') {
      const std::size_t end = pattern.find('}', i);
      if (end == std::string::npos) break;
      const std::string body = pattern.substr(i + 2, end - i - 2);
      const std::size_t colon = body.find(':');
      out.emplace_back(body.substr(0, colon),
                       colon == std::string::npos ? "ident" : body.substr(colon + 1));
      i = end;
    } else if (pattern.compare(i, 4, "(?P<") == 0) {
      const std::size_t end = pattern.find('>', i);
      if (end == std::string::npos) break;
      out.emplace_back(pattern.substr(i + 4, end - i - 4), "group");
      i = end;
    }
  }
  return out;
}

std::string sees_text(unsigned sees) {
  std::string s;
  auto add = [&](unsigned bit, const char* name) {
    if (sees & bit) s += (s.empty() ? "" : ", ") + std::string(name);
  };
  add(k_sees_code, "code");
  add(k_sees_preprocessor, "preprocessor");
  add(k_sees_comments, "comments");
  add(k_sees_strings, "strings");
  return s;
}

bool valid_rule_id(const std::string& id) {
  static const std::regex k_id("[a-z0-9]+(-[a-z0-9]+)*(/[a-z0-9]+(-[a-z0-9]+)*)+");
  return std::regex_match(id, k_id);
}

// A YAML single-quoted scalar.
std::string yq(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

CommandResult run_rules_explain(const std::string& id, const RulesetChoice& rules,
                                const std::string& report_path) {
  CommandResult result;
  RulesetLoadResult loaded = load_ruleset(ruleset_dir_of(rules), rules.extra_rules);
  if (!loaded.ok()) {
    result.diagnostics = std::move(loaded.errors);
    return failed(std::move(result), k_exit_invalid);
  }
  const Ruleset& rs = *loaded.ruleset;
  std::ostringstream o;
  const CompiledRule* rule = nullptr;
  for (const CompiledRule& r : rs.rules) {
    if (r.id() == id) rule = &r;
  }
  if (rule == nullptr) {
    for (const Leftover& lo : rs.leftovers) {
      if (lo.id != id) continue;
      const std::string code =
          !lo.code.empty() ? lo.code
          : lo.scope == Scope::Host   ? std::string(codes::k_leftover_host)
          : lo.scope == Scope::Device ? std::string(codes::k_leftover_device)
                                      : std::string(codes::k_leftover_device) + " (device) / " +
                                            codes::k_leftover_host + " (host)";
      o << "rule " << lo.id << " (leftover check: runs after the last phase)\n"
        << "  scope:    " << scope_name(lo.scope) << "\n"
        << "  reports:  " << severity_name(lo.severity) << " " << code << ": " << lo.message
        << "\n";
      if (!lo.hint.empty()) o << "  hint:     " << lo.hint << "\n";
      result.out = o.str();
      return result;
    }
    result.diagnostics.push_back(error_at(codes::k_bad_value, "", "no rule '" + id + "' in ruleset " + rs.name,
                                          "`gc2cl rules list` shows the ids"));
    return failed(std::move(result), k_exit_invalid);
  }
  const RuleSpec& s = rule->spec;
  const std::size_t phase_no = static_cast<std::size_t>(rule->phase_index);
  o << "rule " << s.id << "\n";
  o << "  file:        " << s.where_rule.file << ":" << s.where_rule.line << "\n";
  o << "  phase:       " << s.phase << " (" << phase_no + 1 << " of " << rs.phases.size() << ")\n";
  o << "  scope:       " << s.scope << "\n";
  o << "  status:      " << s.status << "\n";
  o << "  inside:      " << s.inside << "\n";
  o << "  sees:        " << sees_text(rule->sees) << "\n";
  o << "  description: " << s.description << "\n";
  if (!s.note.empty()) o << "  note:        " << s.note << "\n";
  o << "  pattern:     " << s.pattern << "\n";
  const auto holes = holes_of(s.pattern);
  if (!holes.empty()) {
    o << "  holes:      ";
    for (const auto& [name, kind] : holes) o << " " << name << " (" << kind << ")";
    o << "\n";
  }
  for (const ConditionSpec& c : s.where) {
    if (!c.matches.empty()) o << "  where:       " << c.hole << " matches " << c.matches << "\n";
    if (!c.not_matches.empty()) o << "  where:       " << c.hole << " does not match " << c.not_matches << "\n";
  }
  if (s.repeat) o << "  repeat:      until nothing matches (at most 32 passes)\n";
  if (s.has_replace) {
    o << "  replace:     " << s.replace << "\n";
    for (const auto& [map, entries] : s.maps) {
      o << "  map " << map << ":";
      for (const auto& [from, to] : entries) o << " " << from << "->" << to;
      o << "\n";
    }
  } else {
    o << "  report-only: " << severity_name(rule->severity) << " " << rule->code << ": " << s.message << "\n";
  }
  if (!s.hint.empty()) o << "  hint:        " << s.hint << "\n";
  int examples = 0, untouched = 0;
  for (const ExampleSpec& e : s.examples) (e.untouched ? untouched : examples)++;
  o << "  examples (" << examples << "):\n";
  for (const ExampleSpec& e : s.examples) {
    if (e.untouched) continue;
    o << "    " << quote_text(e.input) << "\n      -> " << quote_text(e.expect) << "\n";
  }
  o << "  untouched (" << untouched << "):\n";
  for (const ExampleSpec& e : s.examples) {
    if (e.untouched) o << "    " << quote_text(e.input) << "\n";
  }
  if (report_path.empty()) {
    o << "  hits:        see \"rules\" in a gc2cl-report.json (or: rules explain " << s.id
      << " --report OUT/gc2cl-report.json)\n";
  } else {
    std::ifstream in(report_path, std::ios::binary);
    nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    if (!in || report.is_discarded() || !report.is_object() || !report.contains("rules") ||
        !report["rules"].is_object()) {
      result.diagnostics.push_back(error_at(codes::k_input, report_path, "not a gc2cl-report.json"));
      return failed(std::move(result), k_exit_invalid);
    }
    const auto& hits = report["rules"];
    if (hits.contains(s.id) && hits[s.id].is_number_integer()) {
      o << "  hits:        " << hits[s.id].get<long long>() << " in " << report_path << "\n";
    } else {
      o << "  hits:        not in " << report_path << " (made with another ruleset)\n";
    }
  }
  result.out = o.str();
  return result;
}

CommandResult run_rules_new(const std::string& id, const RulesetChoice& rules) {
  CommandResult result;
  if (id.empty() || id.front() == '/' || id.find("..") != std::string::npos || !valid_rule_id(id)) {
    result.diagnostics.push_back(error_at(
        codes::k_bad_value, "", "'" + id + "' is not a rule id AREA/NAME",
        "kebab-case parts of [a-z0-9-] joined by '/', e.g. math/fast-exp; no '..', no absolute path"));
    return failed(std::move(result), k_exit_usage);
  }
  const std::string ruleset_dir = ruleset_dir_of(rules);
  // The new file's folder may not exist yet: load the ruleset with the extra folders that do.
  std::vector<std::string> existing;
  for (const std::string& d : rules.extra_rules) {
    std::error_code ec;
    if (fs::exists(d, ec)) existing.push_back(d);
  }
  RulesetLoadResult loaded = load_ruleset(ruleset_dir, existing);
  if (!loaded.ok()) {
    result.diagnostics = std::move(loaded.errors);
    return failed(std::move(result), k_exit_invalid);
  }
  for (const CompiledRule& r : loaded.ruleset->rules) {
    if (r.id() == id) {
      result.diagnostics.push_back(error_at(codes::k_duplicate_id, r.spec.where_rule.file,
                                            "rule '" + id + "' exists already"));
      result.diagnostics.back().line = r.spec.where_rule.line;
      return failed(std::move(result), k_exit_invalid);
    }
  }
  // Where: the last --extra-rules folder, else the ruleset's first rule folder.
  fs::path folder;
  if (!rules.extra_rules.empty()) {
    folder = rules.extra_rules.back();
  } else {
    RulesetReadResult spec = read_ruleset_spec(ruleset_dir, {});
    folder = fs::path(ruleset_dir) / (spec.spec.rule_dirs.empty() ? "rules" : spec.spec.rule_dirs.front());
  }
  const fs::path file = folder / (id + ".yaml");
  std::error_code ec;
  if (fs::exists(file, ec) || fs::is_symlink(file, ec)) {
    result.diagnostics.push_back(error_at(codes::k_out_refused, file.string(),
                                          "exists already: rules new never overwrites"));
    return failed(std::move(result), k_exit_invalid);
  }
  const std::string name = id.substr(id.rfind('/') + 1);
  std::string ident = name;
  for (char& c : ident) if (c == '-') c = '_';
  const std::string phase = loaded.ruleset->phases.front();
  const std::string from = "old_" + ident, to = "new_" + ident;
  std::ostringstream y;
  y << "# " << id << ": scaffolded by `gc2cl rules new`. Edit the pattern, replace, examples and\n"
    << "# untouched cases, then run `gc2cl rules test` (rulesets/README.md describes every key).\n"
    << "rules:\n"
    << "  - id: " << id << "\n"
    << "    phase: " << phase << "\n"
    << "    scope: all\n"
    << "    status: partial\n"
    << "    description: " << yq(from + "(x) -> " + to + "(x) (describe the construct)") << "\n"
    << "    note: " << yq("what it does not cover, and why the rewrite is correct") << "\n"
    << "    pattern: " << yq("\\b" + from + "\\s*\\(${x:arg}\\)") << "\n"
    << "    replace: " << yq(to + "(${x})") << "\n"
    << "    examples:\n"
    << "      - input: " << yq("y = " + from + "(a + b[1]);") << "\n"
    << "        expect: " << yq("y = " + to + "(a + b[1]);") << "\n"
    << "    untouched:\n"
    << "      - " << yq("// " + from + "(a) in a comment") << "\n"
    << "      - " << yq("printf(\"" + from + "(a)\");") << "\n"
    << "      - " << yq("y = my_" + from + "(a);") << "\n";
  fs::create_directories(file.parent_path(), ec);
  const std::string write_error = ec ? ec.message() : write_file_atomically(file.string(), y.str());
  if (!write_error.empty()) {
    result.diagnostics.push_back(error_at(codes::k_write_failed, file.string(), write_error));
    return failed(std::move(result), k_exit_write);
  }
  result.out = "gc2cl rules new: wrote " + file.string() + " (rule " + id + ", phase " + phase +
               ", scope all)\n";
  return result;
}

}  // namespace gc2cl
