#include "managed_memory.h"

#include <cstdlib>
#include <cstring>

#include "error_state.h"

namespace gc2cl {

ManagedMemory::~ManagedMemory() { clear(); }

void ManagedMemory::clear() {
  for (auto& [start, b] : m_blocks) std::free(b.host);
  m_blocks.clear();
}

ManagedMemory::Block* ManagedMemory::find(const void* p) {
  return const_cast<Block*>(static_cast<const ManagedMemory*>(this)->find(p));
}

const ManagedMemory::Block* ManagedMemory::find(const void* p) const {
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  auto it = m_blocks.upper_bound(address);
  if (it == m_blocks.begin()) return nullptr;
  --it;
  const Block& b = it->second;
  return address < it->first + (b.bytes == 0 ? 1 : b.bytes) ? &b : nullptr;
}

cudaError_t ManagedMemory::allocate(DeviceMemory& memory, size_t bytes, void** host_out) {
  if (host_out == nullptr) return fail(cudaErrorInvalidValue, "cudaMallocManaged: null result pointer");
  *host_out = nullptr;
  if (bytes == 0) return fail(cudaErrorInvalidValue, "cudaMallocManaged: 0 bytes");
  Block b;
  b.bytes = bytes;
  // 128-byte aligned, as CUDA's allocations are; zero-filled like a fresh device buffer here.
  b.host = static_cast<char*>(std::aligned_alloc(128, (bytes + 127) / 128 * 128));
  if (b.host == nullptr) return fail(cudaErrorMemoryAllocation, "cudaMallocManaged: host memory exhausted");
  std::memset(b.host, 0, bytes);
  const cudaError_t e = memory.allocate(bytes, &b.device);
  if (e != cudaSuccess) {
    std::free(b.host);
    return e;
  }
  m_blocks[reinterpret_cast<std::uintptr_t>(b.host)] = b;
  *host_out = b.host;
  return cudaSuccess;
}

cudaError_t ManagedMemory::device_address_for_launch(DeviceMemory& memory, const void* p,
                                                     const void** device) {
  Block* b = find(p);
  if (b == nullptr) return fail(cudaErrorInvalidDevicePointer, "not a managed pointer");
  if (!b->device_newer) {
    const cudaError_t e = memory.copy(b->device, b->host, b->bytes, cudaMemcpyHostToDevice);
    if (e != cudaSuccess) return e;
    b->device_newer = true;
  }
  *device = static_cast<const char*>(b->device) + (static_cast<const char*>(p) - b->host);
  return cudaSuccess;
}

cudaError_t ManagedMemory::to_host(DeviceMemory& memory, const void* p) {
  Block* b = find(p);
  if (b == nullptr || !b->device_newer) return cudaSuccess;
  const cudaError_t e = memory.copy(b->host, b->device, b->bytes, cudaMemcpyDeviceToHost);
  if (e == cudaSuccess) b->device_newer = false;
  return e;
}

cudaError_t ManagedMemory::after_synchronize(DeviceMemory& memory) {
  cudaError_t first = cudaSuccess;
  for (auto& [start, b] : m_blocks) {
    if (!b.device_newer) continue;
    const cudaError_t e = memory.copy(b.host, b.device, b.bytes, cudaMemcpyDeviceToHost);
    if (e == cudaSuccess) b.device_newer = false;
    else if (first == cudaSuccess) first = e;
  }
  return first;
}

bool ManagedMemory::release(DeviceMemory& memory, void* p, cudaError_t* result) {
  auto it = m_blocks.find(reinterpret_cast<std::uintptr_t>(p));
  if (it == m_blocks.end()) return false;
  *result = memory.release(it->second.device);
  std::free(it->second.host);
  m_blocks.erase(it);
  return true;
}

}  // namespace gc2cl
