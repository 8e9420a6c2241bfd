// The reference half of `gc2cl verify`: the export's own sources made compilable by the host C++
// compiler. Each CUDA TU goes through the cuda-cpu-reference ruleset (rulesets/cuda-cpu-reference,
// applied by the same RuleEngine as translation, as one document per file) and becomes NAME.cpp;
// headers and plain C/C++ sources are copied; MathWorks runtime files helper_runtime provides are
// left out (its headers are on the reference's include path); cuFFT, cuBLAS and cuSOLVER calls go
// to helper_runtime/reference's host versions of them. They compile with
// `-include cuda_reference.h -I helper_runtime/reference -I helper_runtime/include`.
#pragma once
#include <string>
#include <vector>

#include "diagnostic.h"
#include "rules/ruleset.h"
#include "translate/build_files.h"

namespace gc2cl {

struct ReferenceSources {
  bool failed = false;
  std::vector<OutputFile> files;        // relative to the reference folder
  std::vector<std::string> compile;     // the .cpp/.c of `files` to compile (no example main)
  std::vector<Diagnostic> diagnostics;
  std::string unsupported;              // why this export has no reference ("" = it has)
  std::vector<std::string> libraries;   // linker arguments: FFTW for cuFFT, LAPACKE for cuSOLVER calls
};

ReferenceSources make_reference_sources(const std::string& export_dir, const Ruleset& ruleset);

// Sources neither executable links: a main of its own (example or application mains), and the MEX
// gateway (NAME_mex, NAME_api, *mexapi_version), which needs MATLAB; the harness calls the entry
// point directly instead.
bool left_out_of_build(const std::string& relative_path, const std::string& text);

std::string reference_ruleset_dir();  // rulesets/cuda-cpu-reference of the source tree or install
std::string reference_include_dir();  // helper_runtime/reference

}  // namespace gc2cl
