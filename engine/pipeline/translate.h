// The `gc2cl` commands as library calls: translate (inventory -> split -> rule phases -> leftover
// scan -> emit), scan (the same without writing), rules list|test|lint. engine/main.cc only parses
// arguments, prints what these return and exits with `exit_code`.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cuda_split.h"
#include "diagnostic.h"
#include "rules/ruleset.h"
#include "translate/build_files.h"

namespace gc2cl {

// Exit codes (rulesets/README.md, "Exit codes of gc2cl").
inline constexpr int k_exit_ok = 0;
inline constexpr int k_exit_usage = 1;
inline constexpr int k_exit_invalid = 2;
inline constexpr int k_exit_strict = 3;
inline constexpr int k_exit_write = 4;

struct RulesetChoice {
  std::string ruleset_dir;               // "" = the built-in GPU Coder ruleset
  std::vector<std::string> extra_rules;
};

struct TranslateOptions {
  std::string export_dir;
  std::string out_dir;
  RulesetChoice rules;
  std::string target;        // NAME (rulesets/targets/NAME.yaml beside the ruleset) or FILE; "" = default
  std::string report_path;   // extra copy of the report; "" = none
  std::string diff_path;     // "" = none
  bool strict = false;
  bool dry_run = false;
  bool force = false;
  // Verification: build every emitted .cl (OpenCL device) and compile every .cpp (system C++
  // compiler). Auto (the default): when a platform is there, kernels without one are
  // "unverified"; Required (--check): a missing platform is an error; Off (--no-check).
  enum class Check { Auto, Required, Off } check = Check::Auto;
  int jobs = 1;              // translation units translated in parallel
  // Header folders outside the export for the .cpp compile check (`gc2cl verify --include`).
  std::vector<std::string> include_dirs;
  enum class Noise { Quiet, Normal, Verbose } noise = Noise::Normal;
  // A progress line on stderr (files translated, builds done): the command line sets it for a
  // terminal, or for --progress (progress_line.h).
  bool progress = false;
  std::string device;        // --device SELECTOR: the OpenCL device of the build check ("" = first)
};

struct CommandResult {
  int exit_code = k_exit_ok;
  std::string out;                       // for stdout
  std::vector<Diagnostic> diagnostics;   // for stderr, in order
};

// Time spent verifying, summed over the builds (over the threads with --jobs N).
struct VerificationTime {
  int cl_builds = 0;        // OpenCL builds, isolation rounds included
  double cl_seconds = 0;
  int cpp_compiles = 0;
  double cpp_seconds = 0;
  int cl_cached = 0;        // of the builds and compiles, results from the verification cache
  int cpp_cached = 0;
};

// One translated export, in memory (what `translate` writes and `scan` prints).
struct Translation {
  bool failed = false;                   // a rule application or input error: nothing may be written
  bool write_failed = false;             // the sink refused a file (translation stopped)
  std::vector<OutputFile> files;         // without a sink: sorted by path, report included
  std::size_t file_count = 0;            // outputs made (sent to the sink or kept in files)
  std::string report_json;
  std::string diff;                      // unified diff of every translated file
  std::vector<Diagnostic> diagnostics;   // sorted by file, line, col
  std::vector<KernelRecord> kernels;
  std::string unverified_reason;         // why kernels are "unverified" ("" when they were built)
  VerificationTime verification;         // with a BuildCheck
  int translation_units = 0;
  std::map<std::string, int> rule_hits;  // every rule id, 0 when it never fired
  std::vector<std::pair<std::string, std::vector<std::string>>> file_outputs;  // source -> outputs
};

// `translate --check`: builds what is emitted. An empty callback skips that half.
struct BuildCheck {
  // Builds one emitted .cl (`cl_rel` relative to OUT); false, with the build log, on failure.
  std::function<bool(const std::string& cl_text, const std::string& cl_rel, std::string* log)>
      build_cl;
  // Compiles one emitted .cpp (relative to OUT) once every output but the report is written;
  // false, with the compiler's output, on failure.
  std::function<bool(const std::string& cpp_rel, std::string* output)> compile_cpp;
  std::string out_prefix;             // the folder the compiler sees OUT as ("<prefix>/a.cpp")
  std::vector<Diagnostic> notes;      // e.g. "device check skipped"; go into the report
  std::string no_device_reason;       // why build_cl is empty: kernels are then "unverified"
};

// How translate_export runs: the --check hooks, parallel jobs, a progress callback.
struct RunControl {
  const BuildCheck* check = nullptr;
  int jobs = 1;  // TUs translated at once (std::thread); outputs are identical for every value
  // Called after each inventory entry is emitted: (entries done, entries in all).
  std::function<void(std::size_t done, std::size_t total)> progress;
  // Called, from any thread, after each verification build (a .cl built or a .cpp compiled):
  // (done, expected in all); the total drops as TUs turn out to have no device code.
  std::function<void(int done, int total)> build_progress;
};

// Receives each output file as soon as it is made; returns false to stop (a write failed).
using OutputSink = std::function<bool(const OutputFile&)>;

// Translates `export_dir` (already inventoried and checked) with a loaded ruleset and target.
// `with_diff` builds the diff text too. With a `sink`, outputs are streamed to it (a generated
// build file may follow a copied file of the same path: the later one wins) and `files` stays
// empty, so memory does not grow with the export; without one they are collected in `files`.
Translation translate_export(const std::string& export_dir, const Ruleset& ruleset,
                             const TargetProfile& target, bool with_diff,
                             const OutputSink& sink = {}, const RunControl& control = {});

CommandResult run_translate(const TranslateOptions& options);
CommandResult run_scan(const std::string& export_dir, const RulesetChoice& rules,
                       const std::string& target, bool strict);
CommandResult run_rules(const std::string& action, const RulesetChoice& rules);  // list|test|lint
// `rules explain ID [--report F]`: the rule's pattern, holes, scope, phase, status, examples (and
// its hit count in a report F). `rules new AREA/NAME`: scaffolds AREA/NAME.yaml in the last
// --extra-rules folder or the ruleset's first rule folder; never overwrites (rules_commands.cc).
CommandResult run_rules_explain(const std::string& id, const RulesetChoice& rules,
                                const std::string& report_path);
CommandResult run_rules_new(const std::string& id, const RulesetChoice& rules);

std::string builtin_ruleset_dir();   // rulesets/gpucoder of the source tree or the install
std::string gc2cl_version();

}  // namespace gc2cl
