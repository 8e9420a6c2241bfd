#include "runtime_config.h"

#include <cstdlib>

namespace gc2cl {
namespace {

bool parse_unsigned(const char* text, unsigned long max, unsigned long* out) {
  if (!text || !*text) return false;
  char* end = nullptr;
  const unsigned long v = std::strtoul(text, &end, 10);
  if (*end != '\0' || text[0] == '-' || v > max) return false;
  *out = v;
  return true;
}

bool parse_flag(const char* text, bool* out) {
  const std::string v = text;
  if (v == "1" || v == "on" || v == "yes" || v == "true") {
    *out = true;
    return true;
  }
  if (v == "0" || v == "off" || v == "no" || v == "false" || v.empty()) {
    *out = false;
    return true;
  }
  return false;
}

std::string invalid(const char* name, const char* value, const char* expected) {
  return std::string(name) + "='" + value + "' is invalid (expected " + expected + ")";
}

}  // namespace

bool read_runtime_config(EnvLookup lookup, RuntimeConfig* config, std::string* error) {
  RuntimeConfig c;
  if (const char* v = lookup("GC2CL_PLATFORM")) c.platform = v;
  if (const char* v = lookup("GC2CL_DEVICE")) {
    unsigned long n = 0;
    if (!parse_unsigned(v, 1024, &n)) {
      *error = invalid("GC2CL_DEVICE", v, "a device index");
      return false;
    }
    c.device = static_cast<int>(n);
  }
  if (const char* v = lookup("GC2CL_CLUSTERS")) {
    unsigned long n = 0;
    if (!parse_unsigned(v, 256, &n) || n == 0) {
      *error = invalid("GC2CL_CLUSTERS", v, "a sub-device count from 1 to 256");
      return false;
    }
    c.clusters = static_cast<unsigned>(n);
  }
  if (const char* v = lookup("GC2CL_WAIT")) {
    const std::string w = v;
    if (w == "block" || w.empty()) {
      c.wait = WaitStrategy::block;
    } else if (w == "poll") {
      c.wait = WaitStrategy::poll;
    } else {
      *error = invalid("GC2CL_WAIT", v, "block or poll");
      return false;
    }
  }
  const struct {
    const char* name;
    bool* field;
  } flags[] = {{"GC2CL_PROFILE", &c.profile},
               {"GC2CL_PROGRAM_BINARY", &c.program_binary},
               {"GC2CL_SAVE_BINARY", &c.save_binary},
               {"GC2CL_HOST_MAPPED", &c.host_mapped},
               {"GC2CL_PIN_WORKERS", &c.pin_workers}};
  for (const auto& f : flags) {
    if (const char* v = lookup(f.name)) {
      if (!parse_flag(v, f.field)) {
        *error = invalid(f.name, v, "1 or 0");
        return false;
      }
    }
  }
  if (const char* v = lookup("GC2CL_BUFFER_POOL_MB")) {
    unsigned long n = 0;
    if (!parse_unsigned(v, 1UL << 20, &n)) {
      *error = invalid("GC2CL_BUFFER_POOL_MB", v, "a size in MiB from 0 to 1048576");
      return false;
    }
    c.buffer_pool_mb = n;
  }
  if (const char* v = lookup("GC2CL_KERNEL_DIR")) c.kernel_dir = v;
  if (const char* v = lookup("GC2CL_LAUNCH_LOG")) c.launch_log = v;
  if (const char* v = lookup("GC2CL_BUILD_OPTIONS")) c.extra_build_options = v;
  *config = c;
  return true;
}

}  // namespace gc2cl
