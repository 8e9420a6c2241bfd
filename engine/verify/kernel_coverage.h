// Which kernels a verify run launched, on each side. Both executables run with GC2CL_LAUNCH_LOG
// (the reference's reference_launch.h and the translation's runtime append each launched kernel's
// name); the translation logs OpenCL names, which the translation report maps back to CUDA names.
// A run whose two sides launched different kernels has not computed the same thing, whatever its
// outputs say; a run that launched none has verified no kernel.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

namespace gc2cl {

// The export's kernels, from gc2cl-report.json: CUDA names, OpenCL name -> CUDA name, and each
// CUDA name's translation status (translated, unsupported, ...).
struct KernelCatalog {
  std::set<std::string> cuda_names;
  std::map<std::string, std::string> cuda_name_of;  // OpenCL name -> CUDA name
  std::map<std::string, std::string> status_of;     // CUDA name -> report status
};
KernelCatalog read_kernel_catalog(const std::string& report_path);

// One executable's launch log: the export's kernels it launched (CUDA names, sorted, once each;
// names the catalog does not know, such as helper_runtime's own kernels, are left out) and the one
// launched last, whatever it was ("" when none was).
struct LaunchLog {
  std::vector<std::string> kernels;
  std::string last;
};
LaunchLog read_launch_log(const std::string& path, const KernelCatalog& catalog);

// "" when both launched the same kernels; else what differs, naming the kernels.
std::string launch_difference(const LaunchLog& reference, const LaunchLog& translated);

}  // namespace gc2cl
