// Template: a rule's `replace:` text parsed into literal runs and hole references
// (`${name}`, `${name|map}`, `$$`), checked against the pattern's holes and the rule's maps when
// the ruleset loads, the way RE2's CheckRewriteString checks a rewrite before it is used.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace gc2cl {

class Template {
 public:
  struct Part {
    bool is_hole = false;
    std::string text;  // literal text, or the hole name
    std::string map;   // "" = no map
  };

  // Parses `source`; returns false and sets `*error` on a syntax error (stray '$', bad '${').
  bool parse(const std::string& source, std::string* error);

  const std::vector<Part>& parts() const { return m_parts; }

  // Looks up `value` through map `map_name`; false if the map has no entry for it.
  using Maps = std::map<std::string, std::map<std::string, std::string>>;

 private:
  std::vector<Part> m_parts;
};

}  // namespace gc2cl
