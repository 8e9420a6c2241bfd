// Building and running verify's two executables: the reference (reference_sources.h) and the
// translation (the translate out-dir linked with gc2cl_runtime), each with the same generated
// harness. The host compiler is ${CXX:-c++}; sources are compiled once into objects and linked per
// entry point. Every command's output goes to a log file in the work folder, quoted on failure.
#pragma once
#include <string>
#include <vector>

namespace gc2cl {

struct BuildResult {
  bool ok = false;
  std::string log;  // the compiler's output (tail) on failure
};

enum class Flavor { Reference, Translated };

// With `sanitize` (verify --sanitize) both executables are built under AddressSanitizer and
// UndefinedBehaviorSanitizer, stopping at the first finding with exit code k_sanitizer_exit.
constexpr int k_sanitizer_exit = 78;

// Compiles `sources` (relative to `src_dir`) into objects under `obj_dir`.
BuildResult compile_objects(Flavor flavor, const std::string& src_dir,
                            const std::vector<std::string>& sources, const std::string& obj_dir,
                            const std::vector<std::string>& include_dirs, bool sanitize = false);
// Compiles `harness` and links it with the objects of `obj_dir` into `exe`.
BuildResult link_executable(Flavor flavor, const std::string& harness, const std::string& obj_dir,
                            const std::vector<std::string>& include_dirs, const std::string& exe,
                            const std::vector<std::string>& extra_libs, bool sanitize = false);

// The environment a sanitized executable runs with: leaks not reported (the export's own frees
// are not verify's concern), the first finding stops it with k_sanitizer_exit.
std::vector<std::string> sanitizer_environment();
// The sanitizer's one-line summary in an executable's log ("" when there is none).
std::string sanitizer_summary(const std::string& log);

struct RunResult {
  int exit_code = -1;    // 124: timed out
  std::string log;       // stderr/stdout tail
};
// Runs `exe IN OUT` with `env` ("NAME=value" pairs), at most `timeout_s` seconds.
RunResult run_executable(const std::string& exe, const std::string& in, const std::string& out,
                         const std::vector<std::string>& env, int timeout_s);

// The libraries a translated out-dir needs: gc2cl_runtime (+ blas/solver/fft and the system library
// each runs on, when its sources call them), as linker arguments.
std::vector<std::string> translated_libraries(const std::string& out_dir,
                                              const std::vector<std::string>& sources);

}  // namespace gc2cl
