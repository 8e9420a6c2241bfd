// SARIF 2.1.0 (OASIS) output of gc2cl diagnostics, for code-scanning services and IDE viewers.
// One run, one result per diagnostic, in the given order; rules described from the ruleset.
#pragma once
#include <string>
#include <vector>

#include "diagnostic.h"

namespace gc2cl {

struct SarifTool {
  std::string name = "gc2cl";
  std::string version;
  std::string information_uri;  // "" = omitted
};

struct SarifRule {
  std::string id;               // the gc2cl rule id, e.g. "gpucoder/cublas-call"
  std::string description;      // one line
  std::string help;             // longer text (hint, note); "" = omitted
};

struct SarifOptions {
  // Absolute file:// URI (ending in '/') of the folder diagnostic paths are relative to; "" =
  // paths stay relative with no base (viewers resolve them against the opened folder).
  std::string source_root_uri;
};

// Result ruleId: the diagnostic's rule id, or its code when it has none. The code is also kept in
// each result's properties ("code") and as the rule's name. Deterministic, pretty-printed, ends "\n".
std::string to_sarif(const std::vector<Diagnostic>& diagnostics, const SarifTool& tool,
                     const std::vector<SarifRule>& rules, const SarifOptions& options = {});

// The file:// URI of an absolute directory path, '%'-encoding what a URI cannot hold.
std::string directory_uri(const std::string& absolute_dir);

}  // namespace gc2cl
