// TargetProfile: what one OpenCL target allows (rulesets/targets/*.yaml), loaded as data.
#pragma once
#include <string>
#include <vector>

#include "diagnostic.h"

namespace gc2cl {

enum class PackingPolicy { Never, OverLimit, Always };

struct TargetProfile {
  std::string name;                   // "pocl-cpu", "kalray-mppa-coolidge2", ...
  std::string description;
  PackingPolicy packing = PackingPolicy::Never;
  int max_kernel_args = 0;            // 0 = unlimited
  int max_parameter_size = 0;         // bytes, 0 = unlimited
  int max_work_group_size = 0;        // 0 = unlimited
  bool fp64 = true;                   // doubles available (cl_khr_fp64)
  bool int64 = true;                  // 64-bit integers available (full profile or cles_khr_int64)
  bool embedded_profile = false;
  std::string opencl_c_version = "1.2";
  std::vector<std::string> build_options;  // passed to clBuildProgram by the generated code
  // Whether the OpenCL compiler may fuse a * b + c into one FMA (OpenCL C's default, and nvcc's
  // --fmad=true). Off: every .cl says `#pragma OPENCL FP_CONTRACT OFF`, so kernels round as the
  // export's C++ (and MATLAB) does, the same on every device; `gc2cl verify` then compares them
  // bit for bit against the CPU reference.
  bool fp_contract = false;
  std::string build_system;           // "cmake" (default) or "kalray-make" (also writes a Makefile)
};

// Loads and validates one profile file. Errors name file:line and the offending key.
struct TargetLoadResult {
  bool ok = false;
  TargetProfile profile;
  std::vector<Diagnostic> errors;
};
TargetLoadResult load_target_profile(const std::string& path);

}  // namespace gc2cl
