// Build files for a translated out-dir: a CMake project (library of the export's code, one
// executable per examples/main.*, linking the helper runtime and OpenCL) and, for targets that ask
// for it, a Makefile for the Kalray toolchain.
#pragma once
#include <string>
#include <vector>

#include "target_profile.h"

namespace gc2cl {

struct OutputFile {
  std::string relative_path;  // relative to the out-dir, '/' separated, never absolute or '..'
  std::string bytes;
};

struct TranslatedTu {
  std::string source_path;    // "frenet_planner.cu" or "examples/main.cu", relative to the export
  std::string cpp_path;       // "frenet_planner.cpp"
  std::string cl_path;        // "frenet_planner.cl", "" when the TU has no device code
  bool is_example_main = false;
};

// `other_sources` are plain C/C++ sources of the export copied unchanged (.c/.cpp), which the
// library must compile too. `export_name` names the library (the export folder's name).
// `header_dirs`: the export's folders holding headers besides its top (include/, src/), relative.
std::vector<OutputFile> generate_build_files(const std::vector<TranslatedTu>& tus,
                                             const std::vector<std::string>& other_sources,
                                             const TargetProfile& target,
                                             const std::string& export_name,
                                             const std::vector<std::string>& header_dirs = {});

}  // namespace gc2cl
