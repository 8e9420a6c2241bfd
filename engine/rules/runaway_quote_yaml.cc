#include "rules/runaway_quote_yaml.h"

#include <set>

#include "rules/runaway_quote.h"

namespace gc2cl {
namespace {

// Aliases make the node tree a graph, possibly a cycle (`&a [*a]`): each collection is walked once
// (known by where it starts in the text), and never deeper than any rule file needs.
constexpr int k_max_depth = 64;

std::optional<RunawayQuoteAt> below(const std::string& text, const YAML::Node& node,
                                    std::set<int>* seen, int depth);

}  // namespace

std::optional<RunawayQuoteAt> runaway_quote_below(const std::string& text, const YAML::Node& node) {
  std::set<int> seen;
  return below(text, node, &seen, 0);
}

namespace {

std::optional<RunawayQuoteAt> below(const std::string& text, const YAML::Node& node,
                                    std::set<int>* seen, int depth) {
  if (node.IsMap() || node.IsSequence()) {
    if (depth > k_max_depth || (node.Mark().pos >= 0 && !seen->insert(node.Mark().pos).second))
      return std::nullopt;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (node.IsMap()) {
        if (auto r = below(text, it->first, seen, depth + 1)) return r;
        if (auto r = below(text, it->second, seen, depth + 1)) return r;
      } else if (auto r = below(text, *it, seen, depth + 1)) {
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

}  // namespace
}  // namespace gc2cl
