// The one way the library emulations (cuBLAS over CLBlast, cuFFT over clFFT, cuSOLVER over
// LAPACKE) reach the runtime: hold its lock for the whole call, resolve device pointers through the
// pointer table to a cl_mem and a byte offset, and enqueue on the runtime's queue so that library
// commands keep CUDA's single-stream order with cudaMemcpy and launches.
#ifndef GC2CL_RUNTIME_LIBRARY_BRIDGE_H
#define GC2CL_RUNTIME_LIBRARY_BRIDGE_H

#include <CL/cl.h>

#include <cstddef>
#include <mutex>
#include <string>

namespace gc2cl {

// A device pointer resolved: the allocation's buffer and the byte offset inside it.
struct DeviceRange {
  cl_mem buffer = nullptr;
  size_t offset = 0;
};

// Records the text behind a library status code (gc2cl::library_error_detail()).
void set_library_error(const std::string& detail);

class LibraryCall {
 public:
  // Locks the runtime and makes sure it is initialised (ok() says whether it is).
  LibraryCall();
  // In multi-queue mode (GC2CL_CLUSTERS > 1) waits for the library's commands, so that the next
  // stream command, which may go to another queue, sees their results.
  ~LibraryCall();
  LibraryCall(const LibraryCall&) = delete;
  LibraryCall& operator=(const LibraryCall&) = delete;

  bool ok() const { return m_ok; }
  // [address, address + bytes) must lie inside one live allocation. False (detail recorded, naming
  // `what`) otherwise.
  bool resolve(const void* address, size_t bytes, const char* what, DeviceRange* out);
  // The queue to enqueue library commands on, in stream order: the runtime's only queue, or, with
  // several sub-device queues, queue 0 after everything enqueued so far completed.
  cl_command_queue* queue();
  cl_context context() const;
  // Blocking transfers in stream order (through the runtime's stream, so profiling sees them).
  bool read(const DeviceRange& src, void* dst, size_t bytes);
  bool write(const DeviceRange& dst, const void* src, size_t bytes);

 private:
  std::unique_lock<std::mutex> m_lock;
  bool m_ok = false;
  bool m_enqueued = false;
  cl_command_queue m_queue = nullptr;
};

// Library state that belongs to one OpenCL context (CLBlast's compiled programs, clFFT's baked
// plans) is cached by the cl_context's address. The runtime makes a new context after
// cudaDeviceReset / gc2cl::shutdown; if it got the old one's address, stale state would be found.
// The watch retains every context it has seen (a few per process), so no address is ever reused.
// Watches live for the whole process (never destroyed: OpenCL may be gone at static destruction).
class ContextWatch {
 public:
  // True when `now` differs from the context seen last time (and remembers `now`).
  bool changed(cl_context now);

 private:
  cl_context m_seen = nullptr;
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_LIBRARY_BRIDGE_H
