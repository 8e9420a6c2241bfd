// The CUDA memory API over a MemoryBackend: opaque device addresses from an AddressSpace, the
// PointerTable resolving them, every misuse (double free, unknown pointer, out-of-range copy, a
// device address passed as host memory) answered with a CUDA error code, and named symbols.
#ifndef GC2CL_RUNTIME_DEVICE_MEMORY_H
#define GC2CL_RUNTIME_DEVICE_MEMORY_H

#include <cstddef>
#include <map>
#include <string>

#include "address_space.h"
#include "idle_buffers.h"
#include "memory_backend.h"
#include "opencl_helper.h"
#include "pointer_table.h"

namespace gc2cl {

class DeviceMemory {
 public:
  // `pool_bytes`: how much freed memory is kept for reuse by cudaMalloc (see idle_buffers.h).
  DeviceMemory(MemoryBackend& backend, AddressSpace& space, size_t pool_bytes = 0)
      : m_backend(backend), m_space(space), m_idle(pool_bytes) {}
  ~DeviceMemory() { release_all(); }
  DeviceMemory(const DeviceMemory&) = delete;
  DeviceMemory& operator=(const DeviceMemory&) = delete;

  cudaError_t allocate(size_t bytes, void** out);
  cudaError_t release(void* device_address);
  cudaError_t copy(void* dst, const void* src, size_t bytes, cudaMemcpyKind kind);
  cudaError_t set(void* device_address, int value, size_t bytes);

  void* symbol_address(const char* name, size_t bytes);  // nullptr on failure (recorded)
  cudaError_t copy_to_symbol(const char* name, const void* src, size_t bytes, size_t offset,
                             cudaMemcpyKind kind);
  cudaError_t copy_from_symbol(void* dst, const char* name, size_t bytes, size_t offset,
                               cudaMemcpyKind kind);

  const PointerTable& table() const { return m_table; }
  const IdleBuffers& idle() const { return m_idle; }
  // Frees every allocation, symbol and idle buffer (cudaDeviceReset).
  void release_all();

 private:
  cudaError_t find_device(const void* address, size_t bytes, const char* role,
                          const Allocation** allocation, size_t* offset) const;
  cudaError_t check_host(const void* address, size_t bytes, const char* role) const;
  cudaError_t new_buffer(size_t bytes, BufferHandle* out);
  void release_idle();

  MemoryBackend& m_backend;
  AddressSpace& m_space;
  PointerTable m_table;
  IdleBuffers m_idle;
  std::map<std::string, uintptr_t> m_symbols;
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_DEVICE_MEMORY_H
