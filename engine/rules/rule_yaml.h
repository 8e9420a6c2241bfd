// First loading phase: reads a ruleset folder's YAML (ruleset.yaml + every *.yaml under its
// rule_dirs, sorted by path, + the extra rule folders) into plain RulesetSpec data. The only file
// that includes yaml-cpp. Every problem is collected as a Diagnostic naming file:line:col.
#pragma once
#include <string>
#include <vector>

#include "diagnostic.h"
#include "rules/rule_spec.h"

namespace gc2cl {

struct RulesetReadResult {
  RulesetSpec spec;
  std::vector<Diagnostic> errors;
};

// `ruleset_dir` holds ruleset.yaml. Paths in diagnostics are `ruleset_dir + "/" + relative path`.
RulesetReadResult read_ruleset_spec(const std::string& ruleset_dir,
                                    const std::vector<std::string>& extra_rule_dirs);

// Parses one rule file's text (exposed for tests). `file_label` is what diagnostics call the file.
void read_rule_file(const std::string& file_label, const std::string& yaml_text,
                    std::vector<RuleSpec>* rules, std::vector<Diagnostic>* errors);

// Parses ruleset.yaml's text into `spec` (everything but rules).
void read_ruleset_file(const std::string& file_label, const std::string& yaml_text,
                       RulesetSpec* spec, std::vector<Diagnostic>* errors);

}  // namespace gc2cl
