// translate, scan, diff and review: the commands that read an export with a ruleset and target.
#include <unistd.h>

#include <algorithm>
#include <memory>
#include <thread>

#include "cli/command.h"
#include "pipeline/progress_line.h"
#include "review/review_cli.h"

namespace gc2cl::cli {
namespace {

struct TranslateArgs {
  gc2cl::TranslateOptions options;
  std::string sarif;
  bool check = false, no_check = false, quiet = false, verbose = false, progress = false;
  int jobs = -1;  // -1: not given
};

int run_translate_command(const CLI::App& cmd, TranslateArgs& a) {
  if (int rc = leftover_error(cmd, "translate takes one EXPORT folder")) return rc;
  TranslateOptions& options = a.options;
  if (options.export_dir.empty()) return usage_error(cmd, "translate takes one EXPORT folder");
  if (options.out_dir.empty()) return usage_error(cmd, "translate needs -o OUT");
  options.check = a.check      ? TranslateOptions::Check::Required
                  : a.no_check ? TranslateOptions::Check::Off
                               : TranslateOptions::Check::Auto;
  options.noise = a.quiet     ? TranslateOptions::Noise::Quiet
                  : a.verbose ? TranslateOptions::Noise::Verbose
                              : TranslateOptions::Noise::Normal;
  options.progress = progress_wanted(a.progress, a.quiet);
  if (a.jobs >= 0) {
    options.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  CommandResult result = run_translate(options);
  if (!a.sarif.empty() && !options.dry_run &&
      (result.exit_code == k_exit_ok || result.exit_code == k_exit_strict)) {
    const std::string error = write_run_sarif(result.diagnostics, options.rules, options.export_dir, a.sarif);
    if (!error.empty()) {
      result.diagnostics.push_back({"GC2CL-E022", Severity::Error, a.sarif, 0, 0, "", error, ""});
      result.exit_code = k_exit_write;
    }
  }
  if (a.quiet) {  // errors only
    std::vector<Diagnostic> errors;
    for (Diagnostic& d : result.diagnostics)
      if (d.severity == Severity::Error) errors.push_back(std::move(d));
    result.diagnostics = std::move(errors);
    result.out.clear();
  }
  return finish(result);
}

void add_translate(CLI::App& root, Actions* actions) {
  CLI::App* cmd = add_command(root, "translate", "Translate an export into an OpenCL out-dir");
  cmd->footer(
      "Every .cl is built on the OpenCL device and every .cpp compiled (kernels that do not build are\n"
      "cut and reported); --no-check skips it (kernels are then \"unverified\"), --check makes a\n"
      "missing OpenCL platform an error.");
  auto a = std::make_shared<TranslateArgs>();
  TranslateOptions& o = a->options;
  cmd->add_option("EXPORT", o.export_dir, "The GPU Coder export folder (codegen/lib/NAME)")->type_name("DIR");
  cmd->add_option("-o", o.out_dir, "The out-dir to write (made by gc2cl, or new)")->type_name("OUT");
  add_ruleset_options(cmd, &o.rules);
  add_target_option(cmd, &o.target);
  cmd->add_option("--report", o.report_path, "Also write the report (gc2cl-report.json) here")->type_name("FILE");
  cmd->add_option("--diff", o.diff_path, "Write a unified diff of every translated file")->type_name("FILE");
  cmd->add_option("--sarif", a->sarif, "Write the diagnostics as SARIF 2.1.0")->type_name("FILE");
  cmd->add_flag("--strict", o.strict, "Exit 3 when unsupported constructs or leftovers remain");
  cmd->add_flag("--dry-run", o.dry_run, "Translate and report, write nothing");
  cmd->add_flag("--force", o.force, "Replace an out-dir gc2cl did not make");
  auto* check = cmd->add_flag("--check", a->check, "A missing OpenCL platform is an error (exit 3)");
  auto* no_check = cmd->add_flag("--no-check", a->no_check, "Skip the builds (kernels \"unverified\")");
  check->excludes(no_check);
  add_device_option(cmd, &o.device)->excludes(no_check);
  cmd->add_option("-j,--jobs", a->jobs, "Translation units at once (0 = one per hardware thread; default 1)")
      ->type_name("N")
      ->check(integer_in(0, 9999, "0 = one per hardware thread"));
  auto* quiet = cmd->add_flag("-q,--quiet", a->quiet, "Errors only: no summary, warnings or progress");
  auto* verbose = cmd->add_flag("-v,--verbose", a->verbose, "One line per file, then the rules that fired");
  quiet->excludes(verbose);
  cmd->add_flag("--progress", a->progress,
                "Show progress on stderr even when it is no terminal (default: on a terminal only)")
      ->excludes(quiet);
  (*actions)[cmd] = [cmd, a] { return run_translate_command(*cmd, *a); };
}

struct ReadArgs {
  std::string export_dir, target, out, verify_report;
  RulesetChoice rules;
  bool annotate = false, strict = false;
};

CLI::App* add_reader(CLI::App& root, const std::string& name, const std::string& description, ReadArgs* a) {
  CLI::App* cmd = add_command(root, name, description);
  cmd->add_option("EXPORT", a->export_dir, "The GPU Coder export folder")->type_name("DIR");
  add_ruleset_options(cmd, &a->rules);
  add_target_option(cmd, &a->target);
  return cmd;
}

void add_readers(CLI::App& root, Actions* actions) {
  auto scan = std::make_shared<ReadArgs>();
  CLI::App* s = add_reader(root, "scan", "List the export's files and kernels: what would and would not translate",
                           scan.get());
  s->add_flag("--strict", scan->strict, "Exit 3 when unsupported constructs or leftovers remain");
  (*actions)[s] = [s, scan] {
    if (int rc = leftover_error(*s, "scan takes one EXPORT folder")) return rc;
    if (scan->export_dir.empty()) return usage_error(*s, "scan takes one EXPORT folder");
    return finish(run_scan(scan->export_dir, scan->rules, scan->target, scan->strict));
  };

  auto diff = std::make_shared<ReadArgs>();
  CLI::App* d = add_reader(root, "diff", "Print the translation as a unified diff", diff.get());
  d->add_flag("--annotate", diff->annotate, "Name the rules that made each hunk");
  (*actions)[d] = [d, diff] {
    if (int rc = leftover_error(*d, "diff takes one EXPORT folder")) return rc;
    if (diff->export_dir.empty()) return usage_error(*d, "diff takes one EXPORT folder");
    return finish(run_diff(diff->export_dir, diff->rules, diff->target,
                           diff->annotate ? Annotate::Yes : Annotate::No, color_mode_for(STDOUT_FILENO)));
  };

  auto review = std::make_shared<ReadArgs>();
  CLI::App* r = add_reader(root, "review", "Write a side-by-side HTML review of the translation", review.get());
  r->add_option("-o", review->out, "The HTML page to write")->type_name("REVIEW.html");
  r->add_option("--verify-report", review->verify_report,
                "A verify report to show (default: ./verify-report.json when it names EXPORT)")
      ->type_name("FILE");
  (*actions)[r] = [r, review] {
    if (int rc = leftover_error(*r, "review takes one EXPORT folder")) return rc;
    if (review->export_dir.empty()) return usage_error(*r, "review takes one EXPORT folder");
    if (review->out.empty()) return usage_error(*r, "review needs -o REVIEW.html");
    return finish(run_review(review->export_dir, review->rules, review->target, review->out,
                             review->verify_report));
  };
}

}  // namespace

void add_translate_commands(CLI::App& root, Actions* actions) {
  add_translate(root, actions);
  add_readers(root, actions);
}

}  // namespace gc2cl::cli
