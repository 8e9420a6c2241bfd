#include "doctor/profile_fit.h"

#include <catch2/catch.hpp>

namespace gc2cl {
namespace {

ClDevice pocl_like() {
  ClDevice d;
  d.profile = "FULL_PROFILE";
  d.opencl_c_version = "OpenCL C 1.2 PoCL";
  d.extensions = "cl_khr_byte_addressable_store cl_khr_int64_base_atomics cl_khr_fp64";
  d.max_parameter_size = 1024;
  d.max_work_group_size = 4096;
  return d;
}

TEST_CASE("a full-profile fp64 device satisfies every built-in profile", "[doctor]") {
  const std::vector<TargetProfile> profiles = builtin_target_profiles();
  REQUIRE(profiles.size() >= 3);
  for (const TargetProfile& p : profiles) {
    INFO(p.name);
    CHECK(profile_shortfalls(p, pocl_like()).empty());
  }
}

TEST_CASE("each requirement a device lacks is named", "[doctor]") {
  TargetProfile p;  // fp64, int64, full profile, OpenCL C 1.2
  p.max_parameter_size = 1024;
  p.max_work_group_size = 4096;
  ClDevice d;
  d.profile = "EMBEDDED_PROFILE";
  d.opencl_c_version = "OpenCL C 1.1";
  d.extensions = "cl_khr_fp64x";  // not cl_khr_fp64: extensions are whole words
  d.max_parameter_size = 256;
  d.max_work_group_size = 1024;
  const std::vector<std::string> s = profile_shortfalls(p, d);
  REQUIRE(s.size() == 6);
  CHECK(s[0].find("cl_khr_fp64") == 0);
  CHECK(s[1].find("cles_khr_int64") != std::string::npos);
  CHECK(s[2].find("FULL_PROFILE") == 0);
  CHECK(s[3].find("OpenCL C 1.2") == 0);
  CHECK(s[4] == "max_parameter_size 1024 (device: 256)");
  CHECK(s[5] == "max_work_group_size 4096 (device: 1024)");
  d.extensions = "cles_khr_int64 cl_khr_fp64";
  p.embedded_profile = true;
  p.max_parameter_size = 256;
  p.max_work_group_size = 0;
  d.opencl_c_version = "OpenCL C 2.0";
  CHECK(profile_shortfalls(p, d).empty());
}

}  // namespace
}  // namespace gc2cl
