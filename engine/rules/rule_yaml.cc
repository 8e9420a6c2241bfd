// Reads ruleset YAML into RuleSpec/RulesetSpec. yaml-cpp exceptions are caught here and become
// diagnostics; nothing yaml-cpp-shaped leaves this file.
#include "rules/rule_yaml.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "file_bytes.h"
#include "rules/error_codes.h"
#include "rules/runaway_quote_yaml.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

SpecLocation location_at(const std::string& file, const YAML::Mark& mark) {
  return SpecLocation{file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
}

SpecLocation location_of(const std::string& file, const YAML::Node& node) {
  return location_at(file, node.Mark());
}

// Reads a scalar as a string; reports a shape error otherwise.
bool read_string(const std::string& file, const std::string& rule, const std::string& key,
                 const YAML::Node& value, std::string* out, std::vector<Diagnostic>* errors) {
  if (!value.IsScalar()) {
    errors->push_back(error_at(location_of(file, value), codes::k_bad_shape, rule,
                               "'" + key + "' must be a string"));
    return false;
  }
  *out = value.Scalar();
  return true;
}

bool read_bool(const std::string& file, const std::string& rule, const std::string& key,
               const YAML::Node& value, bool* out, std::vector<Diagnostic>* errors) {
  if (value.IsScalar()) {
    const std::string& s = value.Scalar();
    if (s == "true") { *out = true; return true; }
    if (s == "false") { *out = false; return true; }
  }
  errors->push_back(error_at(location_of(file, value), codes::k_bad_shape, rule,
                             "'" + key + "' must be true or false"));
  return false;
}

bool read_string_list(const std::string& file, const std::string& rule, const std::string& key,
                      const YAML::Node& value, std::vector<std::string>* out,
                      std::vector<Diagnostic>* errors) {
  if (!value.IsSequence()) {
    errors->push_back(error_at(location_of(file, value), codes::k_bad_shape, rule,
                               "'" + key + "' must be a list of strings"));
    return false;
  }
  out->clear();
  bool ok = true;
  for (const YAML::Node& item : value) {
    std::string s;
    if (read_string(file, rule, key + " item", item, &s, errors)) {
      out->push_back(s);
    } else {
      ok = false;
    }
  }
  return ok;
}

std::string known_keys_hint(const std::vector<std::string>& keys) {
  std::string hint = "known keys: ";
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i) hint += ", ";
    hint += keys[i];
  }
  return hint;
}

const std::vector<std::string> k_rule_keys = {
    "id", "phase", "scope", "status", "description", "note", "pattern", "replace", "maps",
    "where", "inside", "sees", "repeat", "message", "hint", "severity", "code", "examples",
    "untouched"};

const std::vector<std::string> k_ruleset_keys = {"name", "description", "phases", "rule_dirs",
                                                 "default_target", "leftovers"};

const std::vector<std::string> k_leftover_keys = {"id", "scope", "pattern", "message", "hint",
                                                  "code", "severity"};

void read_examples(const std::string& file, RuleSpec* rule, const YAML::Node& value,
                   std::vector<Diagnostic>* errors) {
  if (!value.IsSequence()) {
    errors->push_back(error_at(location_of(file, value), codes::k_bad_shape, rule->id,
                               "'examples' must be a list of {input, expect}"));
    return;
  }
  for (const YAML::Node& item : value) {
    if (!item.IsMap()) {
      errors->push_back(error_at(location_of(file, item), codes::k_bad_shape, rule->id,
                                 "an example must be a map with 'input' and 'expect'"));
      continue;
    }
    ExampleSpec ex;
    ex.where = location_of(file, item);
    bool has_input = false, has_expect = false;
    for (auto it = item.begin(); it != item.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (key == "input") {
        has_input = read_string(file, rule->id, "input", it->second, &ex.input, errors);
      } else if (key == "expect") {
        has_expect = read_string(file, rule->id, "expect", it->second, &ex.expect, errors);
      } else {
        errors->push_back(error_at(location_of(file, it->first), codes::k_unknown_key, rule->id,
                                   "unknown key '" + key + "' in example",
                                   "known keys: input, expect"));
      }
    }
    if (!has_input || !has_expect) {
      errors->push_back(error_at(ex.where, codes::k_bad_shape, rule->id,
                                 "an example needs both 'input' and 'expect'"));
      continue;
    }
    rule->examples.push_back(ex);
  }
}

void read_maps(const std::string& file, RuleSpec* rule, const YAML::Node& value,
               std::vector<Diagnostic>* errors) {
  if (!value.IsMap()) {
    errors->push_back(error_at(location_of(file, value), codes::k_bad_shape, rule->id,
                               "'maps' must be a map of name -> {from: to}"));
    return;
  }
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string name = it->first.Scalar();
    if (!it->second.IsMap()) {
      errors->push_back(error_at(location_of(file, it->second), codes::k_bad_shape, rule->id,
                                 "map '" + name + "' must be a map of from: to strings"));
      continue;
    }
    auto& table = rule->maps[name];
    for (auto e = it->second.begin(); e != it->second.end(); ++e) {
      std::string to;
      if (read_string(file, rule->id, "maps." + name, e->second, &to, errors)) {
        table[e->first.Scalar()] = to;
      }
    }
  }
}

void read_where(const std::string& file, RuleSpec* rule, const YAML::Node& value,
                std::vector<Diagnostic>* errors) {
  if (!value.IsMap()) {
    errors->push_back(error_at(location_of(file, value), codes::k_bad_shape, rule->id,
                               "'where' must be a map of hole -> {matches, not_matches}"));
    return;
  }
  for (auto it = value.begin(); it != value.end(); ++it) {
    ConditionSpec cond;
    cond.hole = it->first.Scalar();
    cond.where = location_of(file, it->first);
    if (!it->second.IsMap()) {
      errors->push_back(error_at(location_of(file, it->second), codes::k_bad_shape, rule->id,
                                 "condition on '" + cond.hole + "' must be a map"));
      continue;
    }
    for (auto c = it->second.begin(); c != it->second.end(); ++c) {
      const std::string key = c->first.Scalar();
      if (key == "matches") {
        read_string(file, rule->id, key, c->second, &cond.matches, errors);
      } else if (key == "not_matches") {
        read_string(file, rule->id, key, c->second, &cond.not_matches, errors);
      } else {
        errors->push_back(error_at(location_of(file, c->first), codes::k_unknown_key, rule->id,
                                   "unknown key '" + key + "' in condition",
                                   "known keys: matches, not_matches"));
      }
    }
    rule->where.push_back(cond);
  }
}

void read_rule(const std::string& file, const YAML::Node& node, std::vector<RuleSpec>* rules,
               std::vector<Diagnostic>* errors) {
  RuleSpec rule;
  rule.where_rule = location_of(file, node);
  if (!node.IsMap()) {
    errors->push_back(error_at(rule.where_rule, codes::k_bad_shape, "", "a rule must be a map"));
    return;
  }
  // The id first, so that every later error can name the rule.
  if (YAML::Node id = node["id"]) {
    if (id.IsScalar()) rule.id = id.Scalar();
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    const YAML::Node value = it->second;  // a copy: it->second is a temporary
    rule.key_locations[key] = location_of(file, it->first);
    if (key == "id") {
      read_string(file, rule.id, key, value, &rule.id, errors);
    } else if (key == "phase") {
      read_string(file, rule.id, key, value, &rule.phase, errors);
    } else if (key == "scope") {
      read_string(file, rule.id, key, value, &rule.scope, errors);
    } else if (key == "status") {
      read_string(file, rule.id, key, value, &rule.status, errors);
    } else if (key == "description") {
      read_string(file, rule.id, key, value, &rule.description, errors);
    } else if (key == "note") {
      read_string(file, rule.id, key, value, &rule.note, errors);
    } else if (key == "pattern") {
      read_string(file, rule.id, key, value, &rule.pattern, errors);
      rule.key_locations["pattern.value"] = location_of(file, value);
    } else if (key == "replace") {
      rule.has_replace = read_string(file, rule.id, key, value, &rule.replace, errors);
    } else if (key == "maps") {
      read_maps(file, &rule, value, errors);
    } else if (key == "where") {
      read_where(file, &rule, value, errors);
    } else if (key == "inside") {
      read_string(file, rule.id, key, value, &rule.inside, errors);
    } else if (key == "sees") {
      read_string_list(file, rule.id, key, value, &rule.sees, errors);
    } else if (key == "repeat") {
      read_bool(file, rule.id, key, value, &rule.repeat, errors);
    } else if (key == "message") {
      read_string(file, rule.id, key, value, &rule.message, errors);
    } else if (key == "hint") {
      read_string(file, rule.id, key, value, &rule.hint, errors);
    } else if (key == "severity") {
      read_string(file, rule.id, key, value, &rule.severity, errors);
    } else if (key == "code") {
      read_string(file, rule.id, key, value, &rule.code, errors);
    } else if (key == "examples") {
      read_examples(file, &rule, value, errors);
    } else if (key == "untouched") {
      std::vector<std::string> inputs;
      if (value.IsSequence()) {
        for (const YAML::Node& item : value) {
          ExampleSpec ex;
          ex.where = location_of(file, item);
          ex.untouched = true;
          if (read_string(file, rule.id, "untouched item", item, &ex.input, errors)) {
            ex.expect = ex.input;
            rule.examples.push_back(ex);
          }
        }
      } else {
        errors->push_back(error_at(location_of(file, value), codes::k_bad_shape, rule.id,
                                   "'untouched' must be a list of strings"));
      }
    } else {
      errors->push_back(error_at(location_of(file, it->first), codes::k_unknown_key, rule.id,
                                 "unknown key '" + key + "'", known_keys_hint(k_rule_keys)));
    }
  }
  rules->push_back(std::move(rule));
}

void read_leftover(const std::string& file, const YAML::Node& node, RulesetSpec* spec,
                   std::vector<Diagnostic>* errors) {
  LeftoverSpec lo;
  lo.where = location_of(file, node);
  if (!node.IsMap()) {
    errors->push_back(error_at(lo.where, codes::k_bad_shape, "", "a leftover must be a map"));
    return;
  }
  if (YAML::Node id = node["id"]) {
    if (id.IsScalar()) lo.id = id.Scalar();
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    lo.key_locations[key] = location_of(file, it->first);
    std::string* target = nullptr;
    if (key == "id") target = &lo.id;
    else if (key == "scope") target = &lo.scope;
    else if (key == "pattern") target = &lo.pattern;
    else if (key == "message") target = &lo.message;
    else if (key == "hint") target = &lo.hint;
    else if (key == "code") target = &lo.code;
    else if (key == "severity") target = &lo.severity;
    if (target) {
      read_string(file, lo.id, key, it->second, target, errors);
    } else {
      errors->push_back(error_at(location_of(file, it->first), codes::k_unknown_key, lo.id,
                                 "unknown key '" + key + "' in leftover",
                                 known_keys_hint(k_leftover_keys)));
    }
  }
  spec->leftovers.push_back(std::move(lo));
}

bool is_inside_relative(const std::string& dir) {
  const fs::path p(dir);
  if (dir.empty() || p.is_absolute()) return false;
  for (const fs::path& part : p) {
    if (part == "..") return false;
  }
  return true;
}

bool is_profile_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return name.find("..") == std::string::npos;
}

bool parse_yaml(const std::string& file, const std::string& text, YAML::Node* root,
                std::vector<Diagnostic>* errors) {
  try {
    *root = YAML::Load(text);
    if (const auto open = runaway_quote_below(text, *root)) {
      errors->push_back(error_at(location_at(file, open->mark), codes::k_yaml_syntax, "", open->message,
                                 open->hint));
      return false;
    }
    return true;
  } catch (const YAML::ParserException& e) {
    errors->push_back(error_at(location_at(file, e.mark), codes::k_yaml_syntax, "", "YAML syntax error: " + e.msg));
  } catch (const YAML::Exception& e) {
    errors->push_back(error_at(SpecLocation{file, 0, 0}, codes::k_yaml_syntax, "",
                               std::string("YAML error: ") + e.what()));
  }
  return false;
}

// Every *.yaml below `root`, relative to it, '/'-separated, sorted. Symlinked folders are not
// followed, so a loop cannot hang the loader.
std::vector<std::string> yaml_files_below(const fs::path& root) {
  std::vector<std::string> out;
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && it->path().extension() == ".yaml") {
      out.push_back(it->path().lexically_relative(root).generic_string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string join_path(const std::string& dir, const std::string& rel) {
  if (dir.empty()) return rel;
  if (dir.back() == '/') return dir + rel;
  return dir + "/" + rel;
}

void read_rule_folder(const std::string& label_dir, std::vector<RuleSpec>* rules,
                      std::vector<Diagnostic>* errors) {
  for (const std::string& rel : yaml_files_below(label_dir)) {
    const std::string label = join_path(label_dir, rel);
    std::string text;
    if (!read_file(label, &text)) {
      errors->push_back(error_at(SpecLocation{label, 0, 0}, codes::k_ruleset_io, "",
                                 "cannot read rule file"));
      continue;
    }
    read_rule_file(label, text, rules, errors);
  }
}

}  // namespace

void read_rule_file(const std::string& file_label, const std::string& yaml_text,
                    std::vector<RuleSpec>* rules, std::vector<Diagnostic>* errors) {
  YAML::Node root;
  if (!parse_yaml(file_label, yaml_text, &root, errors)) return;
  if (root.IsNull()) return;  // an empty file holds no rules
  if (!root.IsMap()) {
    errors->push_back(error_at(location_of(file_label, root), codes::k_bad_shape, "",
                               "a rule file must be a map with a 'rules:' list"));
    return;
  }
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (key != "rules") {
      errors->push_back(error_at(location_of(file_label, it->first), codes::k_unknown_key, "",
                                 "unknown key '" + key + "' in rule file",
                                 "a rule file holds one key: rules"));
      continue;
    }
    if (!it->second.IsSequence()) {
      errors->push_back(error_at(location_of(file_label, it->second), codes::k_bad_shape, "",
                                 "'rules' must be a list of rules"));
      continue;
    }
    const YAML::Node list = it->second;  // a copy: it->second is a temporary
    for (const YAML::Node& node : list) read_rule(file_label, node, rules, errors);
  }
}

void read_ruleset_file(const std::string& file_label, const std::string& yaml_text,
                       RulesetSpec* spec, std::vector<Diagnostic>* errors) {
  YAML::Node root;
  if (!parse_yaml(file_label, yaml_text, &root, errors)) return;
  if (!root.IsMap()) {
    errors->push_back(error_at(location_of(file_label, root), codes::k_bad_shape, "",
                               "ruleset.yaml must be a map"));
    return;
  }
  bool has_rule_dirs = false;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.Scalar();
    const YAML::Node value = it->second;  // a copy: it->second is a temporary
    if (key == "name") {
      read_string(file_label, "", key, value, &spec->name, errors);
    } else if (key == "description") {
      read_string(file_label, "", key, value, &spec->description, errors);
    } else if (key == "phases") {
      spec->where_phases = location_of(file_label, it->first);
      read_string_list(file_label, "", key, value, &spec->phases, errors);
    } else if (key == "rule_dirs") {
      has_rule_dirs = read_string_list(file_label, "", key, value, &spec->rule_dirs, errors);
      for (const std::string& dir : spec->rule_dirs) {
        if (!is_inside_relative(dir)) {
          errors->push_back(error_at(location_of(file_label, it->first), codes::k_bad_value, "",
                                     "rule_dirs entry '" + dir + "' leaves the ruleset folder",
                                     "rule_dirs are relative paths inside the ruleset folder"));
        }
      }
    } else if (key == "default_target") {
      if (read_string(file_label, "", key, value, &spec->default_target, errors) &&
          !is_profile_name(spec->default_target)) {
        errors->push_back(error_at(location_of(file_label, it->first), codes::k_bad_value, "",
                                   "default_target '" + spec->default_target +
                                       "' is not a profile name",
                                   "a NAME of ../targets/NAME.yaml: letters, digits, '.', '_', '-'"));
      }
    } else if (key == "leftovers") {
      if (!value.IsSequence()) {
        errors->push_back(error_at(location_of(file_label, value), codes::k_bad_shape, "",
                                   "'leftovers' must be a list"));
        continue;
      }
      for (const YAML::Node& node : value) read_leftover(file_label, node, spec, errors);
    } else {
      errors->push_back(error_at(location_of(file_label, it->first), codes::k_unknown_key, "",
                                 "unknown key '" + key + "' in ruleset.yaml",
                                 known_keys_hint(k_ruleset_keys)));
    }
  }
  if (!has_rule_dirs && spec->rule_dirs.empty()) spec->rule_dirs = {"rules"};
  if (spec->phases.empty()) {
    errors->push_back(error_at(SpecLocation{file_label, 1, 1}, codes::k_bad_shape, "",
                               "ruleset.yaml declares no phases",
                               "add phases: [name, ...] in the order they apply"));
  }
}

RulesetReadResult read_ruleset_spec(const std::string& ruleset_dir,
                                    const std::vector<std::string>& extra_rule_dirs) {
  RulesetReadResult result;
  result.spec.dir = ruleset_dir;
  const std::string ruleset_file = join_path(ruleset_dir, "ruleset.yaml");
  std::string text;
  if (!read_file(ruleset_file, &text)) {
    result.errors.push_back(error_at(SpecLocation{ruleset_file, 0, 0}, codes::k_ruleset_io, "",
                                     "cannot read ruleset.yaml",
                                     "--ruleset names a folder holding ruleset.yaml"));
    return result;
  }
  read_ruleset_file(ruleset_file, text, &result.spec, &result.errors);
  for (const std::string& rel : result.spec.rule_dirs) {
    if (!is_inside_relative(rel)) continue;  // reported above
    const std::string dir = join_path(ruleset_dir, rel);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      result.errors.push_back(error_at(SpecLocation{ruleset_file, 0, 0},
                                       codes::k_ruleset_io, "",
                                       "rule_dirs entry '" + rel + "' is not a folder"));
      continue;
    }
    read_rule_folder(dir, &result.spec.rules, &result.errors);
  }
  for (const std::string& extra : extra_rule_dirs) {
    std::error_code ec;
    if (!fs::is_directory(extra, ec)) {
      result.errors.push_back(error_at(SpecLocation{extra, 0, 0}, codes::k_ruleset_io, "",
                                       "--extra-rules folder does not exist"));
      continue;
    }
    read_rule_folder(extra, &result.spec.rules, &result.errors);
  }
  return result;
}

}  // namespace gc2cl
