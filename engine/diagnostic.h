// Diagnostic: the one format gc2cl reports everything in (errors, unsupported constructs, leftovers).
// Printed as `file:line:col: severity[CODE] rule RULE: message` plus an optional `  hint: ...` line.
#pragma once
#include <string>
#include <vector>

namespace gc2cl {

enum class Severity { Note, Warning, Error };

struct Diagnostic {
  std::string code;      // stable, e.g. "GC2CL-E012" (errors) or "GC2CL-W201" (unsupported construct)
  Severity severity = Severity::Error;
  std::string file;      // path as the user gave it / relative to the export root; "" if none
  int line = 0;          // 1-based; 0 when there is no line
  int col = 0;           // 1-based; 0 when there is no column
  std::string rule;      // rule or generator id, "" if none
  std::string message;
  std::string hint;      // "" if none
};

const char* severity_name(Severity severity);   // "note" | "warning" | "error"
std::string format_diagnostic(const Diagnostic& diagnostic);  // exact text, tested character for character

}  // namespace gc2cl
