// The runtime's settings, read from the environment switches of docs/contracts.md. Parsing is pure
// (the variable lookup is passed in), so it is unit-tested without touching the real environment.
#ifndef GC2CL_RUNTIME_CONFIG_H
#define GC2CL_RUNTIME_CONFIG_H

#include <cstddef>
#include <string>

#include "opencl_helper.h"

namespace gc2cl {

struct RuntimeConfig {
  std::string platform;      // GC2CL_PLATFORM: "" = first platform with a device; digits = index
  int device = 0;            // GC2CL_DEVICE
  unsigned clusters = 1;     // GC2CL_CLUSTERS (1 = no sub-devices)
  WaitStrategy wait = WaitStrategy::block;  // GC2CL_WAIT=block|poll
  bool profile = false;      // GC2CL_PROFILE=1
  std::string kernel_dir;    // GC2CL_KERNEL_DIR
  // GC2CL_LAUNCH_LOG: a file each launch appends its kernel's name to (when it differs from the
  // previous launch's), flushed: gc2cl verify's kernel coverage, and the last launch after a crash.
  std::string launch_log;
  bool program_binary = false;  // GC2CL_PROGRAM_BINARY=1
  bool save_binary = false;     // GC2CL_SAVE_BINARY=1
  std::string extra_build_options;  // GC2CL_BUILD_OPTIONS, appended after the defaults
  // GC2CL_HOST_MAPPED=0 keeps every copy on the queue even where the device's memory is the
  // host's (CL_DEVICE_HOST_UNIFIED_MEMORY), where idle-queue copies are otherwise a memcpy.
  bool host_mapped = true;
  // GC2CL_PIN_WORKERS=0 leaves PoCL's CPU worker threads unpinned (worker_pinning.h).
  bool pin_workers = true;
  size_t buffer_pool_mb = 256;  // GC2CL_BUFFER_POOL_MB: freed device memory kept for reuse (0 = none)
};

using EnvLookup = const char* (*)(const char* name);

// Fills *config; on an invalid value returns false with *error naming the variable and value.
bool read_runtime_config(EnvLookup lookup, RuntimeConfig* config, std::string* error);

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_CONFIG_H
