// The built-in ruleset, parsed once: reading its YAML is most of a small translation (yaml-cpp,
// ~45 M instructions for the ~40 KB of rules: two thirds of `gc2cl rules lint`), so the parsed
// RulesetSpec is kept in the cache folder (cache_dir.h), keyed by the bytes of every ruleset file
// and gc2cl's version, and compiled from there (with every error check) on each run; its RE2s are
// built at load, or on first use once ruleset_validated.h's marker vouches for these bytes.
// Only a ruleset that read without errors is kept, so diagnostics always come from the YAML; only
// the built-in ruleset without --extra-rules, so the cache holds one entry per version.
#pragma once
#include <string>
#include <vector>

#include "rules/rule_yaml.h"
#include "rules/ruleset.h"

namespace gc2cl {

// load_ruleset(ruleset_dir, extra_rule_dirs), from the cache when `cacheable` and it holds the
// ruleset's current bytes.
RulesetLoadResult load_ruleset_cached(const std::string& ruleset_dir,
                                      const std::vector<std::string>& extra_rule_dirs, bool cacheable);

// The binary form kept in the cache (exposed for tests): decode(encode(s)) gives s back.
std::string encode_ruleset_spec(const RulesetSpec& spec);
bool decode_ruleset_spec(const std::string& bytes, RulesetSpec* spec);

}  // namespace gc2cl
