#include "runtime.h"

#include <cstdio>
#include <cstdlib>

#include "error_state.h"
#include "profile_stats.h"

namespace gc2cl {
namespace {
const char* real_getenv(const char* name) { return std::getenv(name); }
void exit_handler() { Runtime::instance().at_exit(); }
}  // namespace

Runtime& Runtime::instance() {
  // Never destroyed: translated code may still call into it from static destructors.
  static Runtime* runtime = new Runtime();
  return *runtime;
}

cudaError_t Runtime::initialize() {
  if (m_failed) return fail(m_init_error, m_init_detail);
  RuntimeConfig config;
  std::string error;
  cudaError_t e = cudaSuccess;
  if (!read_runtime_config(real_getenv, &config, &error)) {
    e = fail(cudaErrorInitializationError, error);
  } else if (!m_space.ok()) {
    e = fail(cudaErrorMemoryAllocation, "cannot reserve host address space for device pointers (mmap)");
  } else {
    if (device_override >= 0) config.device = device_override;
    e = create_cl_setup(config, &m_setup);
  }
  if (e != cudaSuccess) {
    m_failed = true;
    m_init_error = e;
    const std::string detail = last_error_detail();
    const std::string prefix = std::string(cudaGetErrorName(e)) + ": ";
    m_init_detail = detail.compare(0, prefix.size(), prefix) == 0 ? detail.substr(prefix.size()) : detail;
    return e;
  }
  m_config = config;
  // PoCL (the CPU device here, and the Kalray's runtime) starts each command when it is enqueued;
  // other implementations may hold commands until a flush.
  const bool pocl = m_setup.platform_name.find("Portable Computing Language") != std::string::npos;
  m_stream = std::make_unique<ClStream>(m_setup.context, m_setup.queues, config.wait, m_setup.profiling,
                                        m_setup.base_address_align, !pocl, m_setup.address_bits,
                                        config.host_mapped && m_setup.host_unified_memory);
  m_memory = std::make_unique<DeviceMemory>(*m_stream, m_space, config.buffer_pool_mb << 20);
  m_programs = std::make_unique<ProgramCache>(m_setup.context, m_setup.devices, config, m_setup.platform_name);
  m_ready = true;
  if (!m_exit_registered) {
    // Registered after the OpenCL implementation is loaded, so it runs before its teardown.
    std::atexit(exit_handler);
    m_exit_registered = true;
  }
  return cudaSuccess;
}

void Runtime::shutdown() {
  m_last_launch = NdRange();
  if (m_ready) {
    m_stream->synchronize();
    m_managed.clear();
    m_memory->release_all();
    m_programs.reset();
    m_memory.reset();
    m_stream.reset();
    release_cl_setup(&m_setup);
    m_setup = ClSetup();
  }
  m_ready = false;
  m_failed = false;
  device_override = -1;
  reset_error_state();
}

void Runtime::at_exit() {
  std::lock_guard<std::mutex> lock(m_mutex);
  if (!m_ready) return;
  // Only the profile summary needs the device at exit. Draining or releasing anything else here
  // would make the OpenCL implementation compile or run work while the process tears itself down
  // (PoCL's compiler crashed that way on a program whose only launch was still queued); the
  // operating system reclaims everything, as a CUDA process exiting with work queued would.
  if (m_stream->profiling()) {
    m_stream->synchronize();
    const std::string text = format_profile(m_stream->profile().snapshot());
    std::fputs(text.c_str(), stderr);
  }
}

}  // namespace gc2cl
