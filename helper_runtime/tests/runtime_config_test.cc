// Environment switches → RuntimeConfig, through a fake environment.
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "runtime_config.h"

namespace {
std::map<std::string, std::string> g_env;
const char* fake_getenv(const char* name) {
  auto it = g_env.find(name);
  return it == g_env.end() ? nullptr : it->second.c_str();
}
}  // namespace

TEST_CASE("defaults with an empty environment", "[config]") {
  g_env.clear();
  gc2cl::RuntimeConfig c;
  std::string error;
  REQUIRE(gc2cl::read_runtime_config(fake_getenv, &c, &error));
  CHECK(c.platform.empty());
  CHECK(c.device == 0);
  CHECK(c.clusters == 1);
  CHECK(c.wait == gc2cl::WaitStrategy::block);
  CHECK_FALSE(c.profile);
  CHECK_FALSE(c.program_binary);
  CHECK_FALSE(c.save_binary);
  CHECK(c.buffer_pool_mb == 256);
  CHECK(c.pin_workers);
  CHECK(c.launch_log.empty());
}

TEST_CASE("every switch is read", "[config]") {
  g_env = {{"GC2CL_PLATFORM", "Portable"}, {"GC2CL_DEVICE", "1"},        {"GC2CL_CLUSTERS", "4"},
           {"GC2CL_WAIT", "poll"},         {"GC2CL_PROFILE", "1"},       {"GC2CL_KERNEL_DIR", "/k"},
           {"GC2CL_PROGRAM_BINARY", "1"},  {"GC2CL_SAVE_BINARY", "yes"}, {"GC2CL_BUILD_OPTIONS", "-cl-fast-relaxed-math"},
           {"GC2CL_BUFFER_POOL_MB", "0"},  {"GC2CL_PIN_WORKERS", "0"},   {"GC2CL_LAUNCH_LOG", "/tmp/launches"}};
  gc2cl::RuntimeConfig c;
  std::string error;
  REQUIRE(gc2cl::read_runtime_config(fake_getenv, &c, &error));
  CHECK(c.platform == "Portable");
  CHECK(c.device == 1);
  CHECK(c.clusters == 4);
  CHECK(c.wait == gc2cl::WaitStrategy::poll);
  CHECK(c.profile);
  CHECK(c.kernel_dir == "/k");
  CHECK(c.launch_log == "/tmp/launches");
  CHECK(c.program_binary);
  CHECK(c.save_binary);
  CHECK(c.extra_build_options == "-cl-fast-relaxed-math");
  CHECK(c.buffer_pool_mb == 0);
  CHECK_FALSE(c.pin_workers);
}

TEST_CASE("invalid values are errors naming the variable", "[config]") {
  struct Case {
    const char* name;
    const char* value;
    const char* error;
  } cases[] = {
      {"GC2CL_CLUSTERS", "0", "GC2CL_CLUSTERS='0' is invalid (expected a sub-device count from 1 to 256)"},
      {"GC2CL_CLUSTERS", "two", "GC2CL_CLUSTERS='two' is invalid (expected a sub-device count from 1 to 256)"},
      {"GC2CL_CLUSTERS", "-1", "GC2CL_CLUSTERS='-1' is invalid (expected a sub-device count from 1 to 256)"},
      {"GC2CL_WAIT", "sleep", "GC2CL_WAIT='sleep' is invalid (expected block or poll)"},
      {"GC2CL_DEVICE", "x", "GC2CL_DEVICE='x' is invalid (expected a device index)"},
      {"GC2CL_PROFILE", "maybe", "GC2CL_PROFILE='maybe' is invalid (expected 1 or 0)"},
      {"GC2CL_PIN_WORKERS", "auto", "GC2CL_PIN_WORKERS='auto' is invalid (expected 1 or 0)"},
      {"GC2CL_BUFFER_POOL_MB", "lots", "GC2CL_BUFFER_POOL_MB='lots' is invalid (expected a size in MiB from 0 to 1048576)"},
  };
  for (const Case& c : cases) {
    g_env = {{c.name, c.value}};
    gc2cl::RuntimeConfig config;
    std::string error;
    CHECK_FALSE(gc2cl::read_runtime_config(fake_getenv, &config, &error));
    CHECK(error == c.error);
  }
}
