// The seam between the CUDA memory API and the device: buffers and the transfers on them. The
// OpenCL context implements it; tests use a host-memory fake (ninja's DiskInterface idea).
#ifndef GC2CL_RUNTIME_MEMORY_BACKEND_H
#define GC2CL_RUNTIME_MEMORY_BACKEND_H

#include <cstddef>

#include "opencl_helper.h"
#include "pointer_table.h"

namespace gc2cl {

// Offsets and sizes are already validated against the allocation by the caller. Each call
// returns cudaSuccess or a code already recorded through fail() with its detail.
class MemoryBackend {
 public:
  virtual ~MemoryBackend() = default;
  virtual cudaError_t create_buffer(size_t bytes, BufferHandle* out) = 0;
  // Released once the work already queued on it completes.
  virtual void release_buffer(BufferHandle buffer) = 0;
  // Returns once `src` may be reused (the copy itself may still be queued).
  virtual cudaError_t write(BufferHandle dst, size_t offset, const void* src, size_t bytes) = 0;
  // Returns once `dst` holds the data (waits through the configured strategy).
  virtual cudaError_t read(BufferHandle src, size_t offset, void* dst, size_t bytes) = 0;
  virtual cudaError_t copy(BufferHandle src, size_t src_offset, BufferHandle dst, size_t dst_offset,
                           size_t bytes) = 0;
  virtual cudaError_t fill(BufferHandle dst, size_t offset, unsigned char value, size_t bytes) = 0;
  // Returns once every command queued so far is complete (cudaFree's implicit synchronization).
  virtual cudaError_t finish_queued(const char* what) = 0;
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_MEMORY_BACKEND_H
