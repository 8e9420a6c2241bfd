// Which target profiles (rulesets/targets/*.yaml, target_profile.h) an OpenCL device satisfies:
// what a profile lets the translation emit must build and run there.
#pragma once
#include <string>
#include <vector>

#include "pipeline/opencl_devices.h"
#include "target_profile.h"

namespace gc2cl {

// What the device lacks for `profile`, one phrase each ("cl_khr_fp64 (fp64: true)"); empty when
// it satisfies the profile.
//   fp64: true           -> cl_khr_fp64
//   int64: true          -> the full profile, or cles_khr_int64 on an embedded one
//   embedded_profile: false -> FULL_PROFILE (an embedded profile runs on either)
//   opencl_c_version     -> at least that "OpenCL C X.Y"
//   max_parameter_size, max_work_group_size (non-zero) -> the device allows at least that much
std::vector<std::string> profile_shortfalls(const TargetProfile& profile, const ClDevice& device);

// The profiles of the built-in targets folder (rulesets/targets beside the built-in ruleset),
// sorted by name; ones that do not load are skipped.
std::vector<TargetProfile> builtin_target_profiles();

}  // namespace gc2cl
