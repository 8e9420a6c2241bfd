// Runs every rule's examples through that rule alone.
#include "rules/examples.h"

#include <memory>

#include "rules/apply.h"
#include "rules/error_codes.h"

namespace gc2cl {

std::string quote_text(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\\': out += "\\\\"; break;
      case '"': out += "\\\""; break;
      default:
        if (c < 0x20 || c >= 0x7f) {
          static const char* hex = "0123456789abcdef";
          out += "\\x";
          out += hex[c >> 4];
          out += hex[c & 15];
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

ExampleRun run_rule_examples(const Ruleset& ruleset) {
  ExampleRun run;
  for (const CompiledRule& rule : ruleset.rules) {
    RuleEngine engine(ruleset, {&rule});
    const Scope scope = rule.scope == Scope::All ? Scope::Device : rule.scope;
    for (const ExampleSpec& ex : rule.spec.examples) {
      ++run.ran;
      auto source = std::make_shared<const SourceText>("example", ex.input);
      RuleHits hits;
      ApplyOutcome out = engine.apply(Document::from_source("example", source), scope, &hits);
      std::string problem;
      if (out.failed) {
        problem = "application error";
        for (const Diagnostic& d : out.diagnostics) {
          if (d.severity == Severity::Error) problem += ": " + d.message;
        }
      } else if (out.document.text() != ex.expect) {
        problem = std::string(ex.untouched ? "untouched input changed" : "output differs") +
                  ": got " + quote_text(out.document.text()) + ", expected " +
                  quote_text(ex.expect);
      } else if (rule.report_only && !ex.untouched && hits[rule.id()] == 0) {
        problem = "report-only rule did not fire on " + quote_text(ex.input);
      } else if (rule.report_only && ex.untouched && hits[rule.id()] != 0) {
        problem = "report-only rule fired on untouched input " + quote_text(ex.input);
      }
      if (problem.empty()) continue;
      ++run.failed;
      Diagnostic d;
      d.code = codes::k_example_failed;
      d.severity = Severity::Error;
      d.file = ex.where.file;
      d.line = ex.where.line;
      d.col = ex.where.col;
      d.rule = rule.id();
      d.message = (ex.untouched ? "untouched example failed: " : "example failed: ") + problem;
      run.failures.push_back(std::move(d));
    }
  }
  if (run.ran == 0) {
    Diagnostic d;
    d.code = codes::k_no_examples;
    d.severity = Severity::Error;
    d.file = ruleset.dir;
    d.message = "no rule examples ran";
    d.hint = "add examples: and untouched: to the rules; a test that tests nothing fails";
    run.failures.push_back(std::move(d));
  }
  return run;
}

}  // namespace gc2cl
