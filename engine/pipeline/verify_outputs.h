// Verification of what `translate` emits: the .cl built on the OpenCL device, with the kernels
// that break the build cut (build isolation), and the .cpp compiled; compiler messages become
// diagnostics at the original .cu lines. Each build and compile is timed for the summary and
// the report.
#pragma once
#include <atomic>
#include <map>
#include <string>
#include <vector>

#include "cuda_split.h"
#include "diagnostic.h"
#include "pipeline/build_check.h"
#include "pipeline/translate.h"
#include "rules/document.h"

namespace gc2cl {

// The builds and compiles of one run, counted from any thread.
class VerificationClock {
 public:
  // `check` with every build and compile timed into this clock (which must outlive it).
  BuildCheck timed(const BuildCheck& check);
  VerificationTime total() const;

 private:
  std::atomic<int> m_cl_builds{0}, m_cpp_compiles{0};
  std::atomic<long long> m_cl_ns{0}, m_cpp_ns{0};
};

// "gc2cl: verification took: 7 OpenCL builds 0.91 s, 7 C++ compiles 1.40 s" ("" when nothing
// was built), with "(summed over --jobs N)" when N > 1.
std::string verification_line(const VerificationTime& time, int jobs);

// Device half: builds the .cl; when it fails, the build errors become diagnostics at the .cu
// lines and the kernels that break the build are cut (in `doc`) and reported unsupported.
void check_device_build(const BuildCheck& check, const std::string& cl_rel, Document* doc,
                        std::vector<KernelRecord>* kernels, std::vector<Diagnostic>* diags);

// What compile_cpp's output starts with when the compiler crashed or ran past the time limit,
// followed by that reason ("the C++ compiler crashed (signal 11, ...)").
inline constexpr const char* k_compiler_ended = "gc2cl-compiler-ended: ";

// Host half: compiles one emitted .cpp and charges its errors to the .cu lines. A TU stopped by
// a missing MATLAB/SDK header is recorded in `sdk_needed` (SDK -> header) instead.
void check_host_compile(const BuildCheck& check, const std::string& cpp_rel, const LineMap& map,
                        std::vector<Diagnostic>* diags,
                        std::map<std::string, std::string>* sdk_needed);

}  // namespace gc2cl
