#include "library_bridge.h"

#include <cstdint>
#include <cstdio>

#include "gc2cl_library_detail.h"
#include "runtime.h"

namespace gc2cl {
namespace {
thread_local std::string t_library_detail;

std::string hex(const void* p) {
  char text[32];
  std::snprintf(text, sizeof text, "%p", p);
  return text;
}
}  // namespace

const char* library_error_detail() { return t_library_detail.c_str(); }
void set_library_error(const std::string& detail) { t_library_detail = detail; }

LibraryCall::LibraryCall() : m_lock(Runtime::instance().mutex()) {
  Runtime& rt = Runtime::instance();
  m_ok = rt.ready() == cudaSuccess;
  if (!m_ok) set_library_error(std::string("the runtime did not initialise: ") + last_error_detail());
}

LibraryCall::~LibraryCall() {
  Runtime& rt = Runtime::instance();
  if (m_enqueued && rt.setup().queues.size() > 1) clFinish(m_queue);
}

bool LibraryCall::resolve(const void* address, size_t bytes, const char* what, DeviceRange* out) {
  const Allocation* allocation = nullptr;
  size_t offset = 0;
  const auto status = Runtime::instance().memory().table().find_range(reinterpret_cast<uintptr_t>(address),
                                                                      bytes, &allocation, &offset);
  if (status == RangeStatus::ok) {
    out->buffer = static_cast<cl_mem>(allocation->buffer);
    out->offset = offset;
    return true;
  }
  set_library_error(std::string(what) + " " + hex(address) + " (+" + std::to_string(bytes) + " bytes) " +
                    (status == RangeStatus::unknown_address ? "is not inside a live device allocation"
                                                            : "runs past the end of its allocation"));
  return false;
}

cl_command_queue* LibraryCall::queue() {
  Runtime& rt = Runtime::instance();
  if (!m_enqueued) {
    // A single in-order queue already orders the library's commands after the stream's; with one
    // queue per sub-device the stream's last command may sit on another queue.
    if (rt.setup().queues.size() > 1) rt.stream().synchronize();
    rt.stream().external_commands();  // the stream's queue is no longer idle
    m_queue = rt.setup().queues.front();
    m_enqueued = true;
  }
  return &m_queue;
}

cl_context LibraryCall::context() const { return Runtime::instance().setup().context; }

bool LibraryCall::read(const DeviceRange& src, void* dst, size_t bytes) {
  if (Runtime::instance().stream().read(src.buffer, src.offset, dst, bytes) == cudaSuccess) return true;
  set_library_error(std::string("reading device memory failed: ") + last_error_detail());
  return false;
}

bool LibraryCall::write(const DeviceRange& dst, const void* src, size_t bytes) {
  if (Runtime::instance().stream().write(dst.buffer, dst.offset, src, bytes) == cudaSuccess) return true;
  set_library_error(std::string("writing device memory failed: ") + last_error_detail());
  return false;
}

bool ContextWatch::changed(cl_context now) {
  if (now == m_seen) return false;
  m_seen = now;
  if (m_seen) clRetainContext(m_seen);  // never released: see the class comment
  return true;
}

}  // namespace gc2cl
