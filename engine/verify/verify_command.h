// `gc2cl verify EXPORT`: translates the export, builds its CPU reference (the export's own CUDA on
// cuda_reference.h) and the translation into two executables per entry point with one generated
// harness, runs both on the same seeded inputs and compares every output. Exit 0 only when every
// entry point passes every run; 3 when one differs or cannot be verified; 2 for invalid input.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/translate.h"
#include "verify/compare.h"

namespace gc2cl {

struct VerifyOptions {
  std::string export_dir;
  std::string entry;            // "" = every entry point
  std::uint64_t seed = 1;
  int runs = 4;                 // one of each input kind (inputs.h)
  Tolerance tolerance;
  RulesetChoice rules;          // for the translation
  std::string target;           // for the translation
  std::vector<std::string> include_dirs;  // extra header folders for both builds (-I)
  std::string work_dir;         // "" = a temporary folder, removed afterwards
  std::string report_path = "verify-report.json";
  int timeout_s = 300;          // per executable run
  std::string inputs_file;      // --inputs FILE: one run on these bytes (inputs.h) instead of seeded ones
  // --sanitize: both executables under ASan/UBSan, so that undefined behaviour of the export's own
  // code (found in the reference) is told apart from the translation's.
  bool sanitize = false;
  // --budget SECONDS: per entry point, how long the coverage search may try other inputs after
  // the fixed runs left some of the export's kernels unlaunched (0: no search).
  double budget_s = 20;
  bool progress = false;        // a progress line on stderr: the translation, then each run
  std::string device;           // --device SELECTOR (opencl_devices.h): builds and runs there
  // Set by run_verify: the progress sink, and GC2CL_PLATFORM/GC2CL_DEVICE for the translated runs.
  std::function<void(const std::string&)> on_progress;
  std::vector<std::string> device_env;
};

CommandResult run_verify(const VerifyOptions& options);

}  // namespace gc2cl
