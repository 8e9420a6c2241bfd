#include "device_memory.h"

#include <cstdio>
#include <cstring>
#include <vector>

#include "error_state.h"

namespace gc2cl {
namespace {
std::string hex(const void* p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%p", p);
  return buf;
}
uintptr_t addr(const void* p) { return reinterpret_cast<uintptr_t>(p); }
}  // namespace

cudaError_t DeviceMemory::allocate(size_t bytes, void** out) {
  if (!out) return fail(cudaErrorInvalidValue, "cudaMalloc: devPtr is null");
  *out = nullptr;
  const uintptr_t base = m_space.take(bytes);
  if (!base) {
    return fail(cudaErrorMemoryAllocation,
                "cudaMalloc(" + std::to_string(bytes) + "): device address range exhausted");
  }
  BufferHandle buffer = nullptr;
  if (bytes > 0) {
    const cudaError_t e = new_buffer(bytes, &buffer);
    if (e != cudaSuccess) return e;
  }
  if (!m_table.insert(base, bytes, buffer)) {  // cannot happen: addresses are never reused
    if (buffer) m_backend.release_buffer(buffer);
    return fail(cudaErrorUnknown, "cudaMalloc: address range collision");
  }
  *out = reinterpret_cast<void*>(base);
  return cudaSuccess;
}

cudaError_t DeviceMemory::release(void* device_address) {
  if (!device_address) return cudaSuccess;
  Allocation removed;
  if (!m_table.erase(addr(device_address), &removed)) {
    if (m_table.find(addr(device_address))) {
      return fail(cudaErrorInvalidDevicePointer,
                  "cudaFree(" + hex(device_address) + "): not the start of an allocation");
    }
    return fail(cudaErrorInvalidDevicePointer,
                "cudaFree(" + hex(device_address) + "): unknown or already freed device pointer");
  }
  // CUDA's cudaFree may synchronize, and GPU Coder's entry points free every device array at
  // their end: waiting here leaves no command queued when the process exits (a command run
  // while exit() destroys the OpenCL compiler's statics crashed PoCL).
  const cudaError_t settled = m_backend.finish_queued("cudaFree");
  if (removed.buffer) {
    std::vector<BufferHandle> evicted;
    m_idle.put(removed.size, removed.buffer, &evicted);
    for (BufferHandle b : evicted) m_backend.release_buffer(b);
  }
  return settled;
}

cudaError_t DeviceMemory::new_buffer(size_t bytes, BufferHandle* out) {
  if ((*out = m_idle.take(bytes))) return cudaSuccess;
  if (m_idle.count() == 0) return m_backend.create_buffer(bytes, out);
  // Idle memory must never be the reason an allocation fails: on failure, free it and retry.
  const ErrorSnapshot before = save_error_state();
  if (m_backend.create_buffer(bytes, out) == cudaSuccess) return cudaSuccess;
  restore_error_state(before);
  release_idle();
  return m_backend.create_buffer(bytes, out);
}

void DeviceMemory::release_idle() {
  std::vector<BufferHandle> idle;
  m_idle.drain(&idle);
  for (BufferHandle b : idle) m_backend.release_buffer(b);
}

cudaError_t DeviceMemory::find_device(const void* address, size_t bytes, const char* role,
                                      const Allocation** allocation, size_t* offset) const {
  switch (m_table.find_range(addr(address), bytes, allocation, offset)) {
    case RangeStatus::ok:
      return cudaSuccess;
    case RangeStatus::unknown_address:
      return fail(cudaErrorInvalidDevicePointer,
                  std::string(role) + " " + hex(address) + " is not inside a live device allocation");
    case RangeStatus::out_of_range:
      break;
  }
  const Allocation* a = m_table.find(addr(address));
  return fail(cudaErrorInvalidValue,
              std::string(role) + " " + hex(address) + " + " + std::to_string(bytes) +
                  " bytes runs past the end of its allocation (offset " +
                  std::to_string(addr(address) - a->base) + " of " + std::to_string(a->size) + " bytes)");
}

cudaError_t DeviceMemory::check_host(const void* address, size_t bytes, const char* role) const {
  if (!address) return fail(cudaErrorInvalidValue, std::string(role) + " host pointer is null");
  const uintptr_t a = addr(address);
  if (m_space.contains(a) || (bytes > 0 && m_space.contains(a + bytes - 1))) {
    return fail(cudaErrorInvalidValue, std::string(role) + " " + hex(address) +
                                           " is a device address, used as host memory");
  }
  return cudaSuccess;
}

cudaError_t DeviceMemory::copy(void* dst, const void* src, size_t bytes, cudaMemcpyKind kind) {
  // CUDA accepts a 0-byte copy whatever the pointers (GPU Coder's gpuEmx* helpers copy empty and
  // not-yet-allocated emxArrays this way); only the direction is still checked.
  if (bytes == 0) {
    if (kind >= cudaMemcpyHostToHost && kind <= cudaMemcpyDefault) return cudaSuccess;
    return fail(cudaErrorInvalidMemcpyDirection,
                "cudaMemcpy: kind " + std::to_string(static_cast<int>(kind)) + " is not a cudaMemcpyKind");
  }
  if (kind == cudaMemcpyDefault) {
    const bool dst_dev = m_space.contains(addr(dst));
    const bool src_dev = m_space.contains(addr(src));
    kind = dst_dev ? (src_dev ? cudaMemcpyDeviceToDevice : cudaMemcpyHostToDevice)
                   : (src_dev ? cudaMemcpyDeviceToHost : cudaMemcpyHostToHost);
  }
  const Allocation* da = nullptr;
  const Allocation* sa = nullptr;
  size_t doff = 0, soff = 0;
  cudaError_t e = cudaSuccess;
  switch (kind) {
    case cudaMemcpyHostToHost:
      if ((e = check_host(dst, bytes, "cudaMemcpy dst")) != cudaSuccess) return e;
      if ((e = check_host(src, bytes, "cudaMemcpy src")) != cudaSuccess) return e;
      if (bytes) std::memmove(dst, src, bytes);
      return cudaSuccess;
    case cudaMemcpyHostToDevice:
      if ((e = find_device(dst, bytes, "cudaMemcpy HostToDevice dst", &da, &doff)) != cudaSuccess) return e;
      if ((e = check_host(src, bytes, "cudaMemcpy HostToDevice src")) != cudaSuccess) return e;
      return bytes ? m_backend.write(da->buffer, doff, src, bytes) : cudaSuccess;
    case cudaMemcpyDeviceToHost:
      if ((e = find_device(src, bytes, "cudaMemcpy DeviceToHost src", &sa, &soff)) != cudaSuccess) return e;
      if ((e = check_host(dst, bytes, "cudaMemcpy DeviceToHost dst")) != cudaSuccess) return e;
      return bytes ? m_backend.read(sa->buffer, soff, dst, bytes) : cudaSuccess;
    case cudaMemcpyDeviceToDevice:
      if ((e = find_device(dst, bytes, "cudaMemcpy DeviceToDevice dst", &da, &doff)) != cudaSuccess) return e;
      if ((e = find_device(src, bytes, "cudaMemcpy DeviceToDevice src", &sa, &soff)) != cudaSuccess) return e;
      if (bytes == 0 || (da == sa && doff == soff)) return cudaSuccess;
      if (da == sa && doff < soff + bytes && soff < doff + bytes) {
        return fail(cudaErrorInvalidValue, "cudaMemcpy DeviceToDevice: source and destination overlap");
      }
      return m_backend.copy(sa->buffer, soff, da->buffer, doff, bytes);
    default:
      return fail(cudaErrorInvalidMemcpyDirection,
                  "cudaMemcpy: kind " + std::to_string(static_cast<int>(kind)) + " is not a cudaMemcpyKind");
  }
}

cudaError_t DeviceMemory::set(void* device_address, int value, size_t bytes) {
  if (bytes == 0) return cudaSuccess;  // as CUDA: nothing to set, whatever the pointer
  const Allocation* a = nullptr;
  size_t off = 0;
  const cudaError_t e = find_device(device_address, bytes, "cudaMemset", &a, &off);
  if (e != cudaSuccess) return e;
  return bytes ? m_backend.fill(a->buffer, off, static_cast<unsigned char>(value & 0xff), bytes) : cudaSuccess;
}

void* DeviceMemory::symbol_address(const char* name, size_t bytes) {
  if (!name || !*name) {
    fail(cudaErrorInvalidSymbol, "symbol name is empty");
    return nullptr;
  }
  auto it = m_symbols.find(name);
  if (it != m_symbols.end()) {
    const Allocation* a = m_table.find(it->second);
    if (bytes > a->size) {
      fail(cudaErrorInvalidSymbol, std::string("symbol '") + name + "' has " + std::to_string(a->size) +
                                       " bytes, " + std::to_string(bytes) + " requested");
      return nullptr;
    }
    return reinterpret_cast<void*>(it->second);
  }
  void* p = nullptr;
  if (allocate(bytes, &p) != cudaSuccess) return nullptr;
  if (bytes && set(p, 0, bytes) != cudaSuccess) {
    release(p);
    return nullptr;
  }
  m_symbols.emplace(name, addr(p));
  return p;
}

cudaError_t DeviceMemory::copy_to_symbol(const char* name, const void* src, size_t bytes, size_t offset,
                                         cudaMemcpyKind kind) {
  if (kind != cudaMemcpyHostToDevice && kind != cudaMemcpyDeviceToDevice && kind != cudaMemcpyDefault) {
    return fail(cudaErrorInvalidMemcpyDirection, "cudaMemcpyToSymbol: kind must copy to the device");
  }
  if (offset + bytes < offset) return fail(cudaErrorInvalidValue, "cudaMemcpyToSymbol: size overflow");
  const bool known = name && m_symbols.count(name);
  char* base = static_cast<char*>(known ? reinterpret_cast<void*>(m_symbols[name])
                                        : symbol_address(name, offset + bytes));
  if (!base) return peek_last_error();
  if (known && offset + bytes > m_table.find(addr(base))->size) {
    return fail(cudaErrorInvalidValue, std::string("cudaMemcpyToSymbol('") + name + "'): offset " +
                                           std::to_string(offset) + " + " + std::to_string(bytes) +
                                           " bytes exceeds the symbol");
  }
  return copy(base + offset, src, bytes, kind);
}

cudaError_t DeviceMemory::copy_from_symbol(void* dst, const char* name, size_t bytes, size_t offset,
                                           cudaMemcpyKind kind) {
  if (kind != cudaMemcpyDeviceToHost && kind != cudaMemcpyDeviceToDevice && kind != cudaMemcpyDefault) {
    return fail(cudaErrorInvalidMemcpyDirection, "cudaMemcpyFromSymbol: kind must copy from the device");
  }
  auto it = name ? m_symbols.find(name) : m_symbols.end();
  if (it == m_symbols.end()) {
    return fail(cudaErrorInvalidSymbol,
                std::string("cudaMemcpyFromSymbol: unknown symbol '") + (name ? name : "(null)") + "'");
  }
  const Allocation* a = m_table.find(it->second);
  if (offset + bytes < offset || offset + bytes > a->size) {
    return fail(cudaErrorInvalidValue, std::string("cudaMemcpyFromSymbol('") + name +
                                           "'): range exceeds the symbol");
  }
  return copy(dst, reinterpret_cast<char*>(it->second) + offset, bytes, kind);
}

void DeviceMemory::release_all() {
  m_table.for_each([this](const Allocation& a) {
    if (a.buffer) m_backend.release_buffer(a.buffer);
  });
  m_table.clear();
  m_symbols.clear();
  release_idle();
}

}  // namespace gc2cl
