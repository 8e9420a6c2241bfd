// Rule examples (`examples:` and `untouched:`), run the way `gc2cl rules test` runs them: each
// through its rule alone, in a document of the rule's scope, compared byte for byte.
#pragma once
#include <string>
#include <vector>

#include "diagnostic.h"
#include "rules/ruleset.h"

namespace gc2cl {

struct ExampleRun {
  int ran = 0;
  int failed = 0;
  std::vector<Diagnostic> failures;  // GC2CL-E043 per failed example, GC2CL-E044 if none ran
  bool ok() const { return ran > 0 && failed == 0; }
};

ExampleRun run_rule_examples(const Ruleset& ruleset);

// Escapes a text for one-line display in a diagnostic: \n, \t, \r, \\, \" and \xNN.
std::string quote_text(const std::string& text);

}  // namespace gc2cl
