// The review subcommands as library calls, for engine/main.cc: `gc2cl review`, `gc2cl diff` and
// translate's `--sarif`. They run the ordinary translate command into a private temp folder (same
// ruleset and target loading, same diagnostics and exit codes) and present its out-dir.
#pragma once
#include <string>
#include <vector>

#include "pipeline/translate.h"
#include "review/diff_annotate.h"
#include "review/review_command.h"

namespace gc2cl {

// `gc2cl review EXPORT -o HTML [--ruleset DIR] [--extra-rules DIR]... [--target T]
// [--verify-report FILE]`. The page shows a `gc2cl verify` report: FILE, or else a
// verify-report.json in the working directory when it names this export.
// Exit code: translate's (2 invalid input/ruleset or an unreadable FILE, 4 the page could not be
// written).
CommandResult run_review(const std::string& export_dir, const RulesetChoice& rules,
                         const std::string& target, const std::string& html_path,
                         const std::string& verify_report = "");

// `gc2cl diff EXPORT [--annotate] [--ruleset DIR] [--extra-rules DIR]... [--target T]`: `out` is
// the unified diff (annotated with rule ids when asked, coloured per `color`).
CommandResult run_diff(const std::string& export_dir, const RulesetChoice& rules,
                       const std::string& target, Annotate annotate, ColorMode color);

// `gc2cl translate ... --sarif F`: after run_translate, writes its diagnostics as SARIF with the
// rules described from the same ruleset choice. Returns "" or an error message.
std::string write_run_sarif(const std::vector<Diagnostic>& diagnostics, const RulesetChoice& rules,
                            const std::string& export_dir, const std::string& sarif_path);

}  // namespace gc2cl
