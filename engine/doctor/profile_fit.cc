#include "doctor/profile_fit.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "pipeline/translate.h"

namespace gc2cl {
namespace {

// "OpenCL C 1.2 PoCL" -> 102; 0 when unreadable.
int c_version(const std::string& text) {
  int major = 0, minor = 0;
  const std::size_t at = text.find("OpenCL C ");
  const std::string v = at == std::string::npos ? text : text.substr(at + 9);
  if (std::sscanf(v.c_str(), "%d.%d", &major, &minor) != 2) return 0;
  return major * 100 + minor;
}

}  // namespace

std::vector<std::string> profile_shortfalls(const TargetProfile& profile, const ClDevice& device) {
  std::vector<std::string> out;
  const bool full = device.profile == "FULL_PROFILE";
  if (profile.fp64 && !device.has_extension("cl_khr_fp64")) out.push_back("cl_khr_fp64 (fp64: true)");
  if (profile.int64 && !full && !device.has_extension("cles_khr_int64"))
    out.push_back("64-bit integers: FULL_PROFILE or cles_khr_int64 (int64: true)");
  if (!profile.embedded_profile && !full) out.push_back("FULL_PROFILE (embedded_profile: false)");
  if (c_version(device.opencl_c_version) < c_version(profile.opencl_c_version))
    out.push_back("OpenCL C " + profile.opencl_c_version + " (device: " + device.opencl_c_version + ")");
  if (profile.max_parameter_size > 0 &&
      device.max_parameter_size < static_cast<std::uint64_t>(profile.max_parameter_size))
    out.push_back("max_parameter_size " + std::to_string(profile.max_parameter_size) + " (device: " +
                  std::to_string(device.max_parameter_size) + ")");
  if (profile.max_work_group_size > 0 &&
      device.max_work_group_size < static_cast<std::uint64_t>(profile.max_work_group_size))
    out.push_back("max_work_group_size " + std::to_string(profile.max_work_group_size) + " (device: " +
                  std::to_string(device.max_work_group_size) + ")");
  return out;
}

std::vector<TargetProfile> builtin_target_profiles() {
  namespace fs = std::filesystem;
  const fs::path dir = (fs::path(builtin_ruleset_dir()) / ".." / "targets").lexically_normal();
  std::vector<TargetProfile> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() != ".yaml") continue;
    TargetLoadResult t = load_target_profile(it->path().string());
    if (t.ok) out.push_back(std::move(t.profile));
  }
  std::sort(out.begin(), out.end(), [](const TargetProfile& a, const TargetProfile& b) { return a.name < b.name; });
  return out;
}

}  // namespace gc2cl
