#include "rules/rule_spec.h"

#include <utility>

namespace gc2cl {

Diagnostic error_at(const SpecLocation& loc, const char* code, const std::string& rule,
                    std::string message, std::string hint) {
  Diagnostic d;
  d.code = code;
  d.severity = Severity::Error;
  d.file = loc.file;
  d.line = loc.line;
  d.col = loc.col;
  d.rule = rule;
  d.message = std::move(message);
  d.hint = std::move(hint);
  return d;
}

}  // namespace gc2cl
