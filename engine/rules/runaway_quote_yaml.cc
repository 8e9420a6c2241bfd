#include "rules/runaway_quote_yaml.h"

#include "rules/runaway_quote.h"

namespace gc2cl {

std::optional<RunawayQuoteAt> runaway_quote_below(const std::string& text, const YAML::Node& node) {
  if (node.IsMap() || node.IsSequence()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (node.IsMap()) {
        if (auto r = runaway_quote_below(text, it->first)) return r;
        if (auto r = runaway_quote_below(text, it->second)) return r;
      } else if (auto r = runaway_quote_below(text, *it)) {
        return r;
      }
    }
    return std::nullopt;
  }
  if (!node.IsScalar() || node.Tag() != "!" || node.Mark().pos < 0) return std::nullopt;
  const RunawayQuote r = find_runaway_quote(text, static_cast<std::size_t>(node.Mark().pos));
  if (!r.found) return std::nullopt;
  const std::string where = r.swallowed_line > 0 ? "it runs on into '" + r.swallowed_key + ":' on line " +
                                                       std::to_string(r.swallowed_line)
                                                 : "it runs on to the end of the file";
  return RunawayQuoteAt{node.Mark(), "YAML syntax error: quoted string not closed on its line; " + where,
                        "add the closing quote (a multi-line text wants a block scalar: |)"};
}

}  // namespace gc2cl
