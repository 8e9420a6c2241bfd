// Rule application: runs a ruleset's phases over one document (rulesets/README.md, "How a
// ruleset is applied"): matches on the masked current text, overlap check across rules, all edits
// of a phase at once, re-mask between phases, `repeat` passes, report-only findings, hit counts.
// Also the leftover scan that runs after the last phase.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "diagnostic.h"
#include "rules/document.h"
#include "rules/ruleset.h"

namespace gc2cl {

// Hits per rule id; RuleEngine's constructor enters every rule it applies with 0.
using RuleHits = std::map<std::string, int>;

struct ApplyOutcome {
  Document document;
  std::vector<Diagnostic> diagnostics;  // report-only findings and application errors
  bool failed = false;                  // an application error (overlap, repeat limit, unmapped)
};

class RuleEngine {
 public:
  // Applies all of `ruleset`'s rules, or only `only` (rule examples run one rule alone).
  explicit RuleEngine(const Ruleset& ruleset, std::vector<const CompiledRule*> only = {});

  ApplyOutcome apply(Document document, Scope scope, RuleHits* hits) const;
  std::vector<Diagnostic> scan_leftovers(const Document& document, Scope scope) const;

  void register_rules(RuleHits* hits) const;  // enters every rule id with 0 hits

 private:
  struct PhaseRules {
    std::vector<const CompiledRule*> rules;
    bool any_inside = false;
    bool any_repeat = false;
  };
  const Ruleset& m_ruleset;
  std::vector<PhaseRules> m_phases;
  // One pass over a document tells which leftover literals it contains (RE2::Set of them), instead
  // of one memmem per leftover check; null when the set could not be built.
  struct LeftoverPrefilter;
  std::shared_ptr<const LeftoverPrefilter> m_leftover_prefilter;
};

// Where a position of `document`'s current text is reported: the original file and its line:col
// when provenance knows, else the output document and the current text's line:col.
void locate(const Document& document, const SourceText& current, std::size_t offset,
            Diagnostic* diagnostic);

}  // namespace gc2cl
