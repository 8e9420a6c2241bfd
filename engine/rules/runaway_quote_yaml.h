// runaway_quote.h applied to a parsed YAML tree: the first quoted scalar that yaml-cpp let run past
// its line, for the rule, ruleset and target-profile loaders (each reports it with its own code).
#pragma once
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

namespace gc2cl {

struct RunawayQuoteAt {
  YAML::Mark mark;      // where the string opens
  std::string message;  // "YAML syntax error: quoted string not closed on its line; ..."
  std::string hint;
};

// `text` is what `node` was parsed from.
std::optional<RunawayQuoteAt> runaway_quote_below(const std::string& text, const YAML::Node& node);

}  // namespace gc2cl
