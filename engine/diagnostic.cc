// The one diagnostic format: `file:line:col: severity[CODE] rule RULE: message` + `  hint: HINT`.
#include "diagnostic.h"

namespace gc2cl {

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::Note:
      return "note";
    case Severity::Warning:
      return "warning";
    case Severity::Error:
      return "error";
  }
  return "error";
}

std::string format_diagnostic(const Diagnostic& d) {
  std::string out;
  // The location prefix shrinks from the right: no column, then no line, then no file.
  if (!d.file.empty()) {
    out += d.file;
    if (d.line > 0) {
      out += ':' + std::to_string(d.line);
      if (d.col > 0) out += ':' + std::to_string(d.col);
    }
    out += ": ";
  } else if (d.line > 0) {
    out += std::to_string(d.line);
    if (d.col > 0) out += ':' + std::to_string(d.col);
    out += ": ";
  }
  out += severity_name(d.severity);
  if (!d.code.empty()) out += "[" + d.code + "]";
  if (!d.rule.empty()) out += " rule " + d.rule;
  out += ": ";
  out += d.message;
  if (!d.hint.empty()) out += "\n  hint: " + d.hint;
  return out;
}

}  // namespace gc2cl
