// Device buffers freed by cudaFree, kept for the next cudaMalloc of the same size. GPU Coder's entry
// points allocate and free every device array on every call; on a CPU OpenCL driver a fresh
// clCreateBuffer/clReleaseMemObject pair (and the first touch of new pages) costs more per call
// than the copies. Reuse is safe because every command of the stream is ordered after the ones
// before it: a reused buffer's old commands complete before its new ones start. Pure C++.
#ifndef GC2CL_RUNTIME_IDLE_BUFFERS_H
#define GC2CL_RUNTIME_IDLE_BUFFERS_H

#include <cstddef>
#include <list>
#include <utility>
#include <vector>

#include "pointer_table.h"

namespace gc2cl {

class IdleBuffers {
 public:
  // Keeps at most `capacity_bytes` of idle buffers (0 keeps none).
  explicit IdleBuffers(size_t capacity_bytes) : m_capacity(capacity_bytes) {}

  // An idle buffer of exactly `bytes`, most recently freed first; nullptr when there is none.
  BufferHandle take(size_t bytes);
  // Keeps `buffer` (of `bytes`). Buffers that no longer fit the capacity, least recently freed
  // first (possibly `buffer` itself), are appended to *evicted for the caller to release.
  void put(size_t bytes, BufferHandle buffer, std::vector<BufferHandle>* evicted);
  // Hands every idle buffer to *all (cudaDeviceReset, or an allocation that failed).
  void drain(std::vector<BufferHandle>* all);

  size_t bytes() const { return m_bytes; }
  size_t count() const { return m_idle.size(); }

 private:
  size_t m_capacity;
  size_t m_bytes = 0;
  std::list<std::pair<size_t, BufferHandle>> m_idle;  // front = most recently freed
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_IDLE_BUFFERS_H
