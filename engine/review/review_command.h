// The review outputs as the CLI writes them, so engine/main.cc only parses arguments: the HTML page
// of an out-dir, the SARIF file of a run's diagnostics, and the annotated / coloured diff.
// Files are written through a temp file renamed into place (no half-written output).
#pragma once
#include <string>
#include <vector>

#include "diagnostic.h"
#include "review/diff_annotate.h"
#include "review/review_input.h"

namespace gc2cl {

struct Ruleset;

struct ReviewWriteResult {
  bool ok = false;
  std::vector<Diagnostic> errors;   // GC2CL-E020 (report unreadable), E050 (malformed), E022 (write)
};

// `gc2cl review`: reads OUT_DIR's report and texts, describes the rules from `ruleset` (may be
// null), writes the page to `html_path`, with a Verify section when `verify_report_json` is given.
ReviewWriteResult write_review_html(const std::string& export_dir, const std::string& out_dir,
                                    const Ruleset* ruleset, const std::string& html_path,
                                    const std::string& verify_report_json = "");

// Same for a translation held in memory (`gc2cl review EXPORT -o F` translating on the fly):
// `report_json` and `outputs` as the pipeline produced them.
ReviewWriteResult write_review_html(const std::string& export_dir, const std::string& report_json,
                                    const std::vector<OutputFile>& outputs, const Ruleset* ruleset,
                                    const std::string& html_path);

// `--sarif F`: the diagnostics of a run, rules described from `ruleset` (may be null).
// `source_root` is the export folder (absolute or relative to the working directory); "" = none.
ReviewWriteResult write_sarif_file(const std::vector<Diagnostic>& diagnostics, const Ruleset* ruleset,
                                   const std::string& tool_version, const std::string& source_root,
                                   const std::string& sarif_path);

// `gc2cl diff [--annotate]`: the plain diff, annotated with rule ids when `annotate` (needs the
// out-dir's report), coloured for `color`. On a report error the diff is returned unannotated and
// the error is appended to `errors`.
enum class Annotate { No, Yes };
std::string present_diff(const std::string& diff, const std::string& export_dir,
                         const std::string& out_dir, Annotate annotate, ColorMode color,
                         std::vector<Diagnostic>* errors);

}  // namespace gc2cl
