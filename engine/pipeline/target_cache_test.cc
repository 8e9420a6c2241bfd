// The parsed-target cache: the binary form gives back what the YAML gave, a cached load equals a
// fresh one, an edited profile is read again, a profile with errors is never cached.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "pipeline/scoped_cache_dir_for_test.h"
#include "pipeline/target_cache.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

std::string fields(const TargetProfile& p) {
  std::string out = p.name + "|" + p.description + "|" + std::to_string(static_cast<int>(p.packing)) + "|" +
                    std::to_string(p.max_kernel_args) + "|" + std::to_string(p.max_parameter_size) + "|" +
                    std::to_string(p.max_work_group_size) + "|" + std::to_string(p.fp64) +
                    std::to_string(p.int64) + std::to_string(p.embedded_profile) + std::to_string(p.fp_contract) +
                    "|" + p.opencl_c_version + "|" + p.build_system;
  for (const std::string& o : p.build_options) out += "|" + o;
  return out;
}

const char* const k_targets[] = {"pocl-cpu", "kalray-mppa-coolidge2", "opencl-1.2-embedded"};

std::string shipped(const char* name) {
  return std::string(GC2CL_SOURCE_ROOT) + "/rulesets/targets/" + name + ".yaml";
}

TEST_CASE("target cache: the shipped profiles read back from the cache as from their YAML", "[target][cache]") {
  ScopedCacheDir cache;
  for (const char* name : k_targets) {
    INFO(name);
    const TargetLoadResult yaml = load_target_profile(shipped(name));
    REQUIRE(yaml.ok);
    TargetProfile decoded;
    REQUIRE(decode_target_profile(encode_target_profile(yaml.profile), &decoded));
    CHECK(fields(decoded) == fields(yaml.profile));
    const TargetLoadResult first = load_target_profile_cached(shipped(name));  // fills the cache
    const TargetLoadResult second = load_target_profile_cached(shipped(name));
    REQUIRE(first.ok);
    REQUIRE(second.ok);
    CHECK(fields(first.profile) == fields(yaml.profile));
    CHECK(fields(second.profile) == fields(yaml.profile));
  }
  CHECK(cache.entries(".profile") == 3);
  std::string truncated = encode_target_profile(load_target_profile(shipped("pocl-cpu")).profile);
  truncated.pop_back();
  TargetProfile p;
  CHECK_FALSE(decode_target_profile(truncated, &p));
}

TEST_CASE("target cache: an edited profile is read again; one with errors is not cached", "[target][cache]") {
  ScopedCacheDir cache;
  fs::create_directories(cache.dir());
  const fs::path file = cache.dir() / "mine.yaml";
  std::ofstream(file) << "name: mine\nmax_kernel_args: 8\n";
  REQUIRE(load_target_profile_cached(file.string()).ok);
  std::ofstream(file) << "name: mine\nmax_kernel_args: 12\n";
  const TargetLoadResult edited = load_target_profile_cached(file.string());
  REQUIRE(edited.ok);
  CHECK(edited.profile.max_kernel_args == 12);
  CHECK(cache.entries(".profile") == 2);

  std::ofstream(file) << "name: mine\nmax_kernel_args: lots\n";
  const TargetLoadResult bad = load_target_profile_cached(file.string());
  CHECK_FALSE(bad.ok);
  REQUIRE_FALSE(bad.errors.empty());
  CHECK(bad.errors[0].line == 2);
  CHECK(load_target_profile_cached(file.string()).errors.size() == bad.errors.size());  // still from the YAML
  CHECK(cache.entries(".profile") == 2);
}

}  // namespace
}  // namespace gc2cl
