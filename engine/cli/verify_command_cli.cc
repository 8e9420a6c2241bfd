// gc2cl verify: the options, typed, with their ranges; verify_command.h does the work.
#include <memory>

#include "cli/command.h"
#include "pipeline/progress_line.h"
#include "verify/verify_command.h"

namespace gc2cl::cli {
namespace {

struct VerifyArgs {
  VerifyOptions options;
  unsigned long long ulp = 0;
  int runs = 0;
  double rtol = 0, accuracy = 0;
  bool quiet = false, progress = false;
};

int run(const CLI::App& cmd, VerifyArgs& a) {
  if (int rc = leftover_error(cmd, "verify takes one EXPORT folder")) return rc;
  VerifyOptions& o = a.options;
  if (o.export_dir.empty()) return usage_error(cmd, "verify takes one EXPORT folder");
  if (cmd.count("--runs") > 0) o.runs = a.runs;
  if (cmd.count("--ulp") > 0) {
    o.tolerance.ulp = a.ulp;
    o.tolerance.accuracy = 0;  // the ulp bound alone
  }
  if (cmd.count("--accuracy") > 0) o.tolerance.accuracy = a.accuracy;
  if (cmd.count("--rtol") > 0) o.tolerance.rtol = a.rtol;
  o.progress = progress_wanted(a.progress, a.quiet);
  CommandResult result = run_verify(o);
  if (a.quiet) {  // errors only
    std::vector<Diagnostic> errors;
    for (Diagnostic& d : result.diagnostics)
      if (d.severity == Severity::Error) errors.push_back(std::move(d));
    result.diagnostics = std::move(errors);
    result.out.clear();
  }
  return finish(result);
}

}  // namespace

void add_verify_command(CLI::App& root, Actions* actions) {
  CLI::App* cmd = add_command(root, "verify", "Run the export's CUDA on the CPU and its translation on the same inputs");
  cmd->footer(
      "Runs the export's CUDA on the CPU (reference) and its translation on the same seeded inputs and\n"
      "compares every output; writes verify-report.json; exit 0 only if all pass. --sanitize builds both\n"
      "under ASan/UBSan (the export's own undefined behaviour vs ours).");
  auto a = std::make_shared<VerifyArgs>();
  VerifyOptions& o = a->options;
  cmd->add_option("EXPORT", o.export_dir, "The GPU Coder export folder")->type_name("DIR");
  cmd->add_option("--entry", o.entry, "Verify this entry point only (default: every one)")->type_name("NAME");
  cmd->add_option("--seed", o.seed, "Seed of the generated inputs (default 1)")
      ->type_name("S")
      ->check(integer_in(0, ~0ULL));
  auto* runs = cmd->add_option("--runs", a->runs, "Runs per entry point (default 4)")
                   ->type_name("N")
                   ->check(integer_in(1, 1000));
  auto* accuracy = cmd->add_option("--accuracy", a->accuracy,
                                   "Tolerance: K times the reference's own rounding error (default)")
                       ->type_name("K")
                       ->check(real_in(1, 1e6, false, "a factor from 1 to 1e6"));
  auto* ulp = cmd->add_option("--ulp", a->ulp, "Tolerance: at most K ulp apart")
                  ->type_name("K")
                  ->check(integer_in(0, 1ULL << 52));
  auto* rtol = cmd->add_option("--rtol", a->rtol, "Tolerance: relative error below R")
                   ->type_name("R")
                   ->check(real_in(0, 1, true, "a number in (0, 1)"));
  accuracy->excludes(ulp)->excludes(rtol);
  ulp->excludes(rtol);
  cmd->add_option("-o", o.work_dir, "Keep the work folder here (default: a temporary one)")->type_name("WORKDIR");
  auto* inputs = cmd->add_option("--inputs", o.inputs_file, "One run on these input bytes instead of seeded ones")
                     ->type_name("FILE");
  inputs->excludes(runs);
  cmd->add_option("--report", o.report_path, "Where to write the report (default verify-report.json)")
      ->type_name("FILE");
  cmd->add_option("--timeout", o.timeout_s, "Limit per executable run (default 300)")
      ->type_name("SECONDS")
      ->check(integer_in(1, 86400));
  cmd->add_option("--include", o.include_dirs, "Another header folder for both builds (repeatable)")
      ->type_name("DIR")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  add_ruleset_options(cmd, &o.rules);
  add_target_option(cmd, &o.target);
  add_device_option(cmd, &o.device);
  cmd->add_flag("--sanitize", o.sanitize, "Build both executables under ASan/UBSan");
  cmd->add_option("--budget", o.budget_s, "Coverage search per entry point (default 20; 0 = none)")
      ->type_name("SECONDS")
      ->check(integer_in(0, 86400));
  auto* quiet = cmd->add_flag("-q,--quiet", a->quiet, "Errors only: no summary, warnings or progress");
  cmd->add_flag("--progress", a->progress,
                "Show progress on stderr even when it is no terminal (default: on a terminal only)")
      ->excludes(quiet);
  (*actions)[cmd] = [cmd, a] { return run(*cmd, *a); };
}

}  // namespace gc2cl::cli
