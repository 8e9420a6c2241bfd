// The process-wide runtime: lazily created OpenCL setup, memory, stream and program cache behind
// one mutex, torn down by cudaDeviceReset / gc2cl::shutdown and at exit (printing the profile).
#ifndef GC2CL_RUNTIME_RUNTIME_H
#define GC2CL_RUNTIME_RUNTIME_H

#include <memory>
#include <mutex>
#include <string>

#include "address_space.h"
#include "cl_context.h"
#include "cl_memory.h"
#include "device_memory.h"
#include "launch_geometry.h"
#include "managed_memory.h"
#include "program_cache.h"
#include "runtime_config.h"

namespace gc2cl {

class Runtime {
 public:
  static Runtime& instance();
  std::mutex& mutex() { return m_mutex; }

  // Everything below: call with mutex() held.
  // cudaSuccess once initialised; the initialisation error (recorded again) while it fails.
  cudaError_t ready() {
    if (m_ready) return cudaSuccess;
    return initialize();
  }
  DeviceMemory& memory() { return *m_memory; }
  ManagedMemory& managed() { return m_managed; }
  ClStream& stream() { return *m_stream; }
  ProgramCache& programs() { return *m_programs; }
  const RuntimeConfig& config() const { return m_config; }
  const ClSetup& setup() const { return m_setup; }
  AddressSpace& address_space() { return m_space; }
  bool initialised() const { return m_ready; }
  // Releases everything; the environment is read again on next use.
  void shutdown();
  // cudaSetDevice before initialisation overrides GC2CL_DEVICE.
  int device_override = -1;
  // Printed at exit when profiling.
  void at_exit();
  // The NDRange of the newest launch, as enqueued (for gc2cl::last_launch_geometry).
  void note_launch(const NdRange& range) { m_last_launch = range; }
  const NdRange& last_launch() const { return m_last_launch; }

 private:
  Runtime() = default;
  cudaError_t initialize();

  std::mutex m_mutex;
  AddressSpace m_space;  // for the whole process: addresses are never reused, even after a reset
  bool m_ready = false;
  bool m_failed = false;
  cudaError_t m_init_error = cudaSuccess;
  std::string m_init_detail;
  bool m_exit_registered = false;
  RuntimeConfig m_config;
  ClSetup m_setup;
  std::unique_ptr<ClStream> m_stream;
  std::unique_ptr<DeviceMemory> m_memory;
  std::unique_ptr<ProgramCache> m_programs;
  ManagedMemory m_managed;
  NdRange m_last_launch;
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_RUNTIME_H
