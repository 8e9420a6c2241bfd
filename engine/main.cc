// gc2cl: retargets GPU Coder CUDA exports to OpenCL. This file only parses arguments, calls the
// library (pipeline/translate.h), prints what it returns and maps it to the documented exit codes;
// it is also the one place an unexpected exception is caught.
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <thread>
#include <iostream>
#include <string>
#include <vector>

#include "diagnostic.h"
#include "pipeline/cache_command.h"
#include "pipeline/cache_limit.h"
#include "pipeline/translate.h"
#include "review/review_cli.h"
#include "verify/verify_command.h"

namespace {

const char* k_usage =
    "usage:\n"
    "  gc2cl translate EXPORT -o OUT [--ruleset DIR] [--extra-rules DIR]... [--target NAME|FILE]\n"
    "                  [--report FILE] [--diff FILE] [--sarif FILE] [--strict] [--dry-run] [--force]\n"
    "                  [--check | --no-check] [--jobs N] [--quiet | --verbose]\n"
    "      every .cl is built on the OpenCL device and every .cpp compiled (kernels that do not\n"
    "      build are cut and reported); --no-check skips it (kernels are then \"unverified\"),\n"
    "      --check makes a missing OpenCL platform an error\n"
    "  gc2cl diff EXPORT [--annotate] [--ruleset DIR] [--extra-rules DIR]... [--target NAME|FILE]\n"
    "  gc2cl review EXPORT -o REVIEW.html [--ruleset DIR] [--extra-rules DIR]... [--target NAME|FILE]\n"
    "               [--verify-report FILE]   (default: ./verify-report.json when it names EXPORT)\n"
    "  gc2cl scan EXPORT [--ruleset DIR] [--extra-rules DIR]... [--target NAME|FILE] [--strict]\n"
    "  gc2cl verify EXPORT [--entry NAME] [--seed S] [--runs N] [--accuracy K | --ulp K | --rtol R]\n"
    "               [-o WORKDIR]\n"
    "               [--inputs FILE] [--report FILE] [--timeout SECONDS] [--include DIR]...\n"
    "               [--ruleset DIR] [--extra-rules DIR]... [--target NAME|FILE] [--sanitize]\n"
    "               [--budget SECONDS]   (coverage search per entry point, default 20; 0 = none)\n"
    "      runs the export's CUDA on the CPU (reference) and its translation on the same seeded\n"
    "      inputs and compares every output; writes verify-report.json; exit 0 only if all pass;\n"
    "      --sanitize builds both under ASan/UBSan (the export's own undefined behaviour vs ours)\n"
    "  gc2cl rules list|test|lint [--ruleset DIR] [--extra-rules DIR]...\n"
    "  gc2cl rules explain ID [--report gc2cl-report.json] [--ruleset DIR] [--extra-rules DIR]...\n"
    "  gc2cl rules new AREA/NAME [--ruleset DIR | --extra-rules DIR]\n"
    "  gc2cl cache info|prune|clear\n"
    "      the cache folder ($GC2CL_CACHE_DIR, default ~/.cache/gc2cl): its areas, pruned now, emptied;\n"
    "      verify/ is kept under $GC2CL_CACHE_MAX (bytes or K/M/G, default 512M)\n"
    "  gc2cl --version | --help\n"
    "\n"
    "exit codes: 0 ok, 1 usage, 2 invalid ruleset/target/input or refused out-dir,\n"
    "            3 --strict and unsupported constructs or leftovers remain, or --check found\n"
    "              build errors in the emitted code or no OpenCL platform, 4 write failure\n"
    "The rule language and report format: rulesets/README.md\n";

int usage_error(const std::string& message) {
  std::cerr << "gc2cl: " << message << "\n" << k_usage;
  return gc2cl::k_exit_usage;
}

int finish(const gc2cl::CommandResult& result) {
  for (const gc2cl::Diagnostic& d : result.diagnostics) {
    std::cerr << gc2cl::format_diagnostic(d) << "\n";
  }
  std::cout << result.out << std::flush;
  return result.exit_code;
}

struct Args {
  std::vector<std::string> positional;
  std::string out, ruleset, target, report, diff, sarif;
  std::vector<std::string> extra_rules;
  bool strict = false, dry_run = false, force = false, annotate = false, check = false;
  bool no_check = false;
  bool sanitize = false;  // verify --sanitize
  bool quiet = false, verbose = false;
  std::string jobs;
  std::string entry, seed, runs, ulp, rtol, timeout, budget, accuracy;  // verify
  std::vector<std::string> include_dirs;              // verify --include
  std::string inputs;                                 // verify --inputs
  std::string verify_report;                          // review --verify-report
};

// Parses options shared by the subcommands; `allowed` lists the ones this subcommand takes.
bool parse(int argc, char** argv, int first, const std::vector<std::string>& allowed, Args* args,
           std::string* error) {
  auto allowed_option = [&](const std::string& o) {
    for (const std::string& a : allowed) {
      if (a == o) return true;
    }
    return false;
  };
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-') {
      if (!allowed_option(a)) {
        *error = "unknown option '" + a + "'";
        return false;
      }
      if (a == "--strict") { args->strict = true; continue; }
      if (a == "--dry-run") { args->dry_run = true; continue; }
      if (a == "--force") { args->force = true; continue; }
      if (a == "--check") { args->check = true; continue; }
      if (a == "--no-check") { args->no_check = true; continue; }
      if (a == "--quiet" || a == "-q") { args->quiet = true; continue; }
      if (a == "--verbose" || a == "-v") { args->verbose = true; continue; }
      if (a == "--annotate") { args->annotate = true; continue; }
      if (a == "--sanitize") { args->sanitize = true; continue; }
      if (i + 1 >= argc) {
        *error = "option '" + a + "' needs a value";
        return false;
      }
      const std::string v = argv[++i];
      if (a == "-o") args->out = v;
      else if (a == "--ruleset") args->ruleset = v;
      else if (a == "--extra-rules") args->extra_rules.push_back(v);
      else if (a == "--target") args->target = v;
      else if (a == "--report") args->report = v;
      else if (a == "--diff") args->diff = v;
      else if (a == "--sarif") args->sarif = v;
      else if (a == "--jobs" || a == "-j") args->jobs = v;
      else if (a == "--entry") args->entry = v;
      else if (a == "--include") args->include_dirs.push_back(v);
      else if (a == "--inputs") args->inputs = v;
      else if (a == "--verify-report") args->verify_report = v;
      else if (a == "--seed") args->seed = v;
      else if (a == "--runs") args->runs = v;
      else if (a == "--ulp") args->ulp = v;
      else if (a == "--rtol") args->rtol = v;
      else if (a == "--timeout") args->timeout = v;
      else if (a == "--budget") args->budget = v;
      else if (a == "--accuracy") args->accuracy = v;
      continue;
    }
    args->positional.push_back(a);
  }
  return true;
}

int run(int argc, char** argv) {
  if (argc < 2) return usage_error("no command given");
  const std::string command = argv[1];
  if (command == "--version") {
    std::cout << "gc2cl " << gc2cl::gc2cl_version() << "\n";
    return gc2cl::k_exit_ok;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << k_usage;
    return gc2cl::k_exit_ok;
  }
  Args args;
  std::string error;
  if (command == "translate") {
    if (!parse(argc, argv, 2,
               {"-o", "--ruleset", "--extra-rules", "--target", "--report", "--diff", "--sarif",
                "--strict", "--dry-run", "--force", "--check", "--no-check", "--jobs", "-j", "--quiet",
                "-q", "--verbose", "-v"},
               &args, &error)) {
      return usage_error(error);
    }
    if (args.positional.size() != 1) return usage_error("translate takes one EXPORT folder");
    if (args.out.empty()) return usage_error("translate needs -o OUT");
    gc2cl::TranslateOptions options;
    options.export_dir = args.positional[0];
    options.out_dir = args.out;
    options.rules = {args.ruleset, args.extra_rules};
    options.target = args.target;
    options.report_path = args.report;
    options.diff_path = args.diff;
    options.strict = args.strict;
    options.dry_run = args.dry_run;
    options.force = args.force;
    if (args.check && args.no_check) return usage_error("--check and --no-check exclude each other");
    options.check = args.check      ? gc2cl::TranslateOptions::Check::Required
                    : args.no_check ? gc2cl::TranslateOptions::Check::Off
                                    : gc2cl::TranslateOptions::Check::Auto;
    if (args.quiet && args.verbose) return usage_error("--quiet and --verbose exclude each other");
    options.noise = args.quiet     ? gc2cl::TranslateOptions::Noise::Quiet
                    : args.verbose ? gc2cl::TranslateOptions::Noise::Verbose
                                   : gc2cl::TranslateOptions::Noise::Normal;
    options.progress = isatty(STDERR_FILENO) != 0;
    if (!args.jobs.empty()) {
      // --jobs N: N translation units at once; 0 = one per hardware thread. Default 1.
      if (args.jobs.size() > 4 || args.jobs.find_first_not_of("0123456789") != std::string::npos) {
        return usage_error("--jobs takes a number (0 = one per hardware thread)");
      }
      const int n = std::stoi(args.jobs);
      options.jobs = n > 0 ? n : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    }
    gc2cl::CommandResult result = gc2cl::run_translate(options);
    if (!args.sarif.empty() && !args.dry_run &&
        (result.exit_code == gc2cl::k_exit_ok || result.exit_code == gc2cl::k_exit_strict)) {
      std::string sarif_error = gc2cl::write_run_sarif(result.diagnostics, options.rules,
                                                       options.export_dir, args.sarif);
      if (!sarif_error.empty()) {
        result.diagnostics.push_back({"GC2CL-E022", gc2cl::Severity::Error, args.sarif, 0, 0, "",
                                      sarif_error, ""});
        result.exit_code = gc2cl::k_exit_write;
      }
    }
    if (args.quiet) {  // errors only
      std::vector<gc2cl::Diagnostic> errors;
      for (gc2cl::Diagnostic& d : result.diagnostics) {
        if (d.severity == gc2cl::Severity::Error) errors.push_back(std::move(d));
      }
      result.diagnostics = std::move(errors);
      result.out.clear();
    }
    return finish(result);
  }
  if (command == "diff") {
    if (!parse(argc, argv, 2, {"--annotate", "--ruleset", "--extra-rules", "--target"}, &args,
               &error)) {
      return usage_error(error);
    }
    if (args.positional.size() != 1) return usage_error("diff takes one EXPORT folder");
    return finish(gc2cl::run_diff(args.positional[0], {args.ruleset, args.extra_rules}, args.target,
                                  args.annotate ? gc2cl::Annotate::Yes : gc2cl::Annotate::No,
                                  gc2cl::color_mode_for(STDOUT_FILENO)));
  }
  if (command == "review") {
    if (!parse(argc, argv, 2, {"-o", "--ruleset", "--extra-rules", "--target", "--verify-report"},
               &args, &error)) {
      return usage_error(error);
    }
    if (args.positional.size() != 1) return usage_error("review takes one EXPORT folder");
    if (args.out.empty()) return usage_error("review needs -o REVIEW.html");
    return finish(gc2cl::run_review(args.positional[0], {args.ruleset, args.extra_rules}, args.target,
                                    args.out, args.verify_report));
  }
  if (command == "scan") {
    if (!parse(argc, argv, 2, {"--ruleset", "--extra-rules", "--target", "--strict"}, &args,
               &error)) {
      return usage_error(error);
    }
    if (args.positional.size() != 1) return usage_error("scan takes one EXPORT folder");
    return finish(gc2cl::run_scan(args.positional[0], {args.ruleset, args.extra_rules},
                                  args.target, args.strict));
  }
  if (command == "verify") {
    if (!parse(argc, argv, 2,
               {"-o", "--entry", "--seed", "--runs", "--ulp", "--rtol", "--report", "--timeout",
                "--include", "--inputs", "--ruleset", "--extra-rules", "--target", "--sanitize", "--budget", "--accuracy"},
               &args, &error)) {
      return usage_error(error);
    }
    if (args.positional.size() != 1) return usage_error("verify takes one EXPORT folder");
    gc2cl::VerifyOptions options;
    options.export_dir = args.positional[0];
    options.entry = args.entry;
    options.rules = {args.ruleset, args.extra_rules};
    options.target = args.target;
    options.work_dir = args.out;
    options.include_dirs = args.include_dirs;
    options.inputs_file = args.inputs;
    options.sanitize = args.sanitize;
    if (!args.inputs.empty() && !args.runs.empty()) return usage_error("--inputs and --runs exclude each other");
    if (!args.report.empty()) options.report_path = args.report;
    auto number = [](const std::string& v, unsigned long long max, unsigned long long* out) {
      if (v.empty() || v.size() > 19 || v.find_first_not_of("0123456789") != std::string::npos) return false;
      *out = std::stoull(v);
      return *out <= max;
    };
    unsigned long long n = 0;
    if (!args.seed.empty()) {
      if (!number(args.seed, ~0ULL, &n)) return usage_error("--seed takes a non-negative integer");
      options.seed = n;
    }
    if (!args.runs.empty()) {
      if (!number(args.runs, 1000, &n) || n == 0) return usage_error("--runs takes 1 to 1000");
      options.runs = static_cast<int>(n);
    }
    if (!args.ulp.empty() && !args.rtol.empty()) return usage_error("--ulp and --rtol exclude each other");
    if (!args.accuracy.empty() && (!args.ulp.empty() || !args.rtol.empty())) {
      return usage_error("--accuracy excludes --ulp and --rtol");
    }
    if (!args.ulp.empty()) {
      if (!number(args.ulp, 1ULL << 52, &n)) return usage_error("--ulp takes a non-negative integer");
      options.tolerance.ulp = n;
      options.tolerance.accuracy = 0;  // the ulp bound alone
    }
    if (!args.accuracy.empty()) {
      char* end = nullptr;
      const double k = std::strtod(args.accuracy.c_str(), &end);
      if (end == args.accuracy.c_str() || *end != '\0' || !(k >= 1.0) || k > 1e6) {
        return usage_error("--accuracy takes a factor from 1 to 1e6");
      }
      options.tolerance.accuracy = k;
    }
    if (!args.rtol.empty()) {
      char* end = nullptr;
      const double r = std::strtod(args.rtol.c_str(), &end);
      if (end == args.rtol.c_str() || *end != '\0' || !(r > 0.0) || r >= 1.0) {
        return usage_error("--rtol takes a number in (0, 1)");
      }
      options.tolerance.rtol = r;
    }
    if (!args.timeout.empty()) {
      if (!number(args.timeout, 86400, &n) || n == 0) return usage_error("--timeout takes 1 to 86400 seconds");
      options.timeout_s = static_cast<int>(n);
    }
    if (!args.budget.empty()) {
      if (!number(args.budget, 86400, &n)) return usage_error("--budget takes 0 to 86400 seconds");
      options.budget_s = static_cast<double>(n);
    }
    return finish(gc2cl::run_verify(options));
  }
  if (command == "rules") {
    if (!parse(argc, argv, 2, {"--ruleset", "--extra-rules", "--report"}, &args, &error)) {
      return usage_error(error);
    }
    if (args.positional.empty()) return usage_error("rules takes one of list, test, lint, explain, new");
    const std::string& action = args.positional[0];
    const gc2cl::RulesetChoice choice{args.ruleset, args.extra_rules};
    if (action == "explain" || action == "new") {
      if (args.positional.size() != 2) {
        return usage_error("rules " + action + " takes one " + (action == "new" ? "AREA/NAME" : "rule ID"));
      }
      if (action == "new" && !args.report.empty()) return usage_error("unknown option '--report'");
      return finish(action == "explain"
                        ? gc2cl::run_rules_explain(args.positional[1], choice, args.report)
                        : gc2cl::run_rules_new(args.positional[1], choice));
    }
    if (!args.report.empty()) return usage_error("unknown option '--report'");
    if (args.positional.size() != 1) return usage_error("rules takes one of list, test, lint, explain, new");
    if (action != "list" && action != "test" && action != "lint") {
      return usage_error("unknown rules action '" + action + "'");
    }
    return finish(gc2cl::run_rules(action, choice));
  }
  if (command == "cache") {
    if (!parse(argc, argv, 2, {}, &args, &error)) return usage_error(error);
    if (args.positional.size() != 1) return usage_error("cache takes one of info, prune, clear");
    const std::string& action = args.positional[0];
    if (action != "info" && action != "prune" && action != "clear") {
      return usage_error("unknown cache action '" + action + "'");
    }
    const gc2cl::CacheMax max = gc2cl::cache_max_from_env();
    if (!max.error.empty()) return usage_error(max.error);
    return finish(gc2cl::run_cache(action, max.bytes));
  }
  return usage_error("unknown command '" + command + "'");
}

}  // namespace

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // Big blocks (a scan's token array, each phase's document text) come from the heap and are
  // reused there, instead of a fresh mmap() each whose pages all fault in again: 60 of a small
  // export's 520 page faults (~8% of its time on a paravirtualised machine), and 13% of a 1 M-line
  // export's time. glibc still maps memory should the heap be unable to grow.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "gc2cl: internal error: " << e.what() << "\n";
    return gc2cl::k_exit_invalid;
  }
}
