// Template parsing. Expansion lives with rule application (apply.cc), which has the hole values.
#include "rules/template.h"

namespace gc2cl {

bool Template::parse(const std::string& source, std::string* error) {
  m_parts.clear();
  std::string literal;
  auto flush = [&] {
    if (!literal.empty()) m_parts.push_back(Part{false, literal, ""});
    literal.clear();
  };
  for (std::size_t i = 0; i < source.size(); ++i) {
    const char c = source[i];
    if (c != '$') {
      literal += c;
      continue;
    }
    if (i + 1 < source.size() && source[i + 1] == '$') {
      literal += '$';
      ++i;
      continue;
    }
    if (i + 1 >= source.size() || source[i + 1] != '{') {
      *error = "stray '$' at offset " + std::to_string(i) + " of the template; write $$ for a dollar";
      return false;
    }
    const std::size_t close = source.find('}', i + 2);
    if (close == std::string::npos) {
      *error = "unterminated '${' at offset " + std::to_string(i) + " of the template";
      return false;
    }
    std::string body = source.substr(i + 2, close - i - 2);
    std::string map;
    const std::size_t bar = body.find('|');
    if (bar != std::string::npos) {
      map = body.substr(bar + 1);
      body = body.substr(0, bar);
    }
    if (body.empty() || body.find(':') != std::string::npos || (bar != std::string::npos && map.empty())) {
      *error = "invalid template reference '${" + source.substr(i + 2, close - i - 2) +
               "}': write ${hole} or ${hole|map}";
      return false;
    }
    flush();
    m_parts.push_back(Part{true, body, map});
    i = close;
  }
  flush();
  return true;
}

}  // namespace gc2cl
