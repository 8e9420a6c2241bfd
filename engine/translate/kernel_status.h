// After the device rule phases and the leftover scan: kernels whose device code (their own body or a
// helper they call) still holds an unsupported construct are downgraded to "unsupported", and those
// kernels and helpers are cut from the .cl so that the rest of the file still builds.
#pragma once
#include <string>
#include <vector>

#include "cuda_split.h"
#include "diagnostic.h"

namespace gc2cl {

// True for the diagnostics that mean "this code is not translated": warnings and errors with codes
// GC2CL-W2xx (unsupported constructs), GC2CL-W3xx (leftover CUDA tokens) and GC2CL-E*. Target
// capability warnings (GC2CL-W4xx) and notes do not count.
bool means_untranslated(const Diagnostic& diagnostic);

struct DowngradeResult {
  std::string cl_text;                 // the .cl without the functions below
  std::vector<std::string> omitted;    // kernels and helpers cut, in .cl order
};

// `diagnostics`: the device document's rule and leftover findings. They are charged by line:
// located in `source_path` (the .cu, via provenance) against DeviceFunctionRecord line ranges, or
// in `cl_path` (generated text) against the functions found in `cl_text`. Updates `kernels`.
DowngradeResult downgrade_kernels(const std::vector<Diagnostic>& diagnostics,
                                  const std::string& source_path, const std::string& cl_path,
                                  const std::string& cl_text,
                                  const std::vector<DeviceFunctionRecord>& functions,
                                  std::vector<KernelRecord>* kernels);

struct FoundFunction {
  std::string name;
  std::size_t decl_begin = 0;  // first byte of the declaration (after comments)
  std::size_t body_end = 0;    // one past the closing '}'
};
// Top-level function definitions of an OpenCL C text: NAME(...) { ... } at brace depth 0.
std::vector<FoundFunction> find_definitions(const std::string& text);
// 1-based line of a byte offset.
int line_at(const std::string& text, std::size_t offset);

// Removes the definitions of `names` from an OpenCL C text (each replaced by a one-line comment
// naming `reason`); prototypes and everything else stay.
std::string omit_device_functions(const std::string& cl_text, const std::vector<std::string>& names,
                                  const std::string& reason);

}  // namespace gc2cl
