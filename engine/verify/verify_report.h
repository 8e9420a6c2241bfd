// What `gc2cl verify` found, as verify-report.json (keys sorted, no timestamps, paths as given) and
// as the terminal summary: per entry point and run, pass/fail; per differing output the first
// differing index, both values, the largest errors and the kernels that wrote it.
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "verify/compare.h"
#include "verify/kernel_coverage.h"
#include "verify/output_writers.h"

namespace gc2cl {

struct OutputResult {
  OutputComparison comparison;
  std::vector<KernelRef> kernels;
  std::vector<std::string> kernel_status;  // translation report status of each kernel
};

struct RunRecord {
  int run = 0;
  std::string kind;           // uniform | zeros | edge
  bool pass = false;
  std::string error;          // an executable failed ("" = both ran)
  // The reference met undefined behaviour (an integer division by zero traps on the CPU, not on
  // a GPU): no defined answer, so the run is neither a pass nor a failure.
  // Also set when the run compared no value, or the reference launched no kernel: nothing of
  // the translation's kernels was checked, which is not a pass.
  bool not_comparable = false;
  std::vector<OutputResult> outputs;
  // The export's kernels each side launched (GC2CL_LAUNCH_LOG); a difference fails the run.
  LaunchLog reference_launches, translated_launches;
  std::string coverage_error;   // "" = both launched the same kernels
  // The entry-point call's wall time on each side (the harness's OUT.time); < 0: not measured.
  double reference_seconds = -1, translated_seconds = -1;
  std::uint64_t values_compared() const;
};

struct EntryRecord {
  std::string name;
  std::string header;
  int line = 0;
  std::string status;         // pass | fail | not_compared | unsupported | error (pass: every run
                              // that could be compared passed, and at least one could;
                              // not_compared: none could)
  std::string reason;         // unsupported / error: why
  std::vector<RunRecord> runs;
  int search_attempts = 0;      // inputs the coverage search tried on the reference
  double search_seconds = 0;    // and how long it took
};

struct VerifyRecord {
  std::string export_dir;
  std::string ruleset;        // translation ruleset folder ("" = built-in)
  std::string target;         // as given ("" = the ruleset's default)
  std::uint64_t seed = 1;
  int runs = 4;                 // one of each input kind (inputs.h)
  Tolerance tolerance;
  std::vector<EntryRecord> entries;
  std::set<std::string> kernels;   // the export's kernels (CUDA names, from the translation report)
  bool all_pass() const;
  // The export's kernels the reference launched in some run of some entry point.
  std::set<std::string> kernels_exercised() const;
};

std::string verify_report_json(const VerifyRecord& record);
std::string verify_summary(const VerifyRecord& record, const std::string& report_path);

}  // namespace gc2cl
