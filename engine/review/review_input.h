// ReviewInput: everything a reviewer needs about one translation (each source file, what it became,
// which rule wrote which bytes, diagnostics, kernels, rule hits), read back from an out-dir's
// gc2cl-report.json and the two folders. The HTML review, SARIF and annotated diff are built on it.
#pragma once
#include <string>
#include <vector>

#include "cuda_split.h"
#include "diagnostic.h"
#include "span.h"
#include "translate/build_files.h"

namespace gc2cl {

// One edit: the rule (or generator) `rule` replaced `source` in the original with `output` in the
// emitted text. Either span may be empty (a pure insertion / a deletion).
struct ProvenanceEntry {
  std::string rule;
  Span source;
  Span output;
};

struct EmittedText {
  std::string relative_path;   // "frenet_planner.cl", relative to the out-dir
  std::string text;
  std::vector<ProvenanceEntry> provenance;  // in the order the report lists them
};

struct ReviewFile {
  std::string source_path;     // relative to the export root, '/' separated
  std::string kind;            // the report's classification ("cuda_tu", "header", "copy", ...)
  std::string original;
  std::vector<EmittedText> outputs;  // empty when the file was not emitted
};

struct RuleInfo {
  std::string id;
  int hits = 0;
  std::string description;
  std::string status;          // supported | partial | unsupported | ""
  std::string message;         // report rules: the message they attach
};

struct ReviewInput {
  std::string tool_name = "gc2cl";
  std::string tool_version;
  std::string export_name;     // the export folder's name
  std::string target;          // target profile name
  std::vector<ReviewFile> files;
  std::vector<KernelRecord> kernels;
  std::vector<Diagnostic> diagnostics;
  std::vector<RuleInfo> rules; // every rule of the ruleset, fired or not, sorted by id
  std::string verify_report_json;  // a `gc2cl verify` report to show ("" = none)
};

struct ReviewLoadResult {
  bool ok = false;
  ReviewInput input;
  std::vector<Diagnostic> errors;  // GC2CL-E020 unreadable input, GC2CL-E050 malformed report
};

// Reads `report_path` (default: OUT_DIR/gc2cl-report.json) and the texts it names. Paths in the
// report are relative to the export (sources) and to the out-dir (outputs). Never throws.
ReviewLoadResult load_review_input(const std::string& export_dir, const std::string& out_dir,
                                   const std::string& report_path = "");

// Same, from the report text already in memory (tests; `gc2cl translate` before it writes files).
ReviewLoadResult parse_review_report(const std::string& report_json, const std::string& export_dir,
                                     const std::string& out_dir);

// From a translation held in memory (`gc2cl review EXPORT` needs no out-dir on disk): the emitted
// texts are looked up in `outputs` by relative path instead of being read.
ReviewLoadResult parse_review_report(const std::string& report_json, const std::string& export_dir,
                                     const std::vector<OutputFile>& outputs);

// Fills description/status/message of `input->rules` from `described` (matched by id). A described
// id the report does not list (a leftover check) is added when a diagnostic names it, with the
// number of such diagnostics as hits; all are added (0 hits) when the report lists no rules.
void merge_rule_descriptions(ReviewInput* input, const std::vector<RuleInfo>& described);

}  // namespace gc2cl
