// Unified memory (cudaMallocManaged) on OpenCL 1.2, where the host cannot touch a buffer the device
// uses: each managed block is real host memory (what the host code dereferences) paired with a
// device allocation. A launch that takes a managed pointer uploads the block first, unless the
// device already holds the newer copy; cudaDeviceSynchronize brings every block the device may
// have written back to the host. That is CUDA's contract for devices without concurrent managed
// access: the host touches managed memory only after a synchronize.
#ifndef GC2CL_RUNTIME_MANAGED_MEMORY_H
#define GC2CL_RUNTIME_MANAGED_MEMORY_H

#include <cstdint>
#include <map>

#include "device_memory.h"

namespace gc2cl {

class ManagedMemory {
 public:
  ManagedMemory() = default;
  ManagedMemory(const ManagedMemory&) = delete;
  ManagedMemory& operator=(const ManagedMemory&) = delete;
  ~ManagedMemory();

  cudaError_t allocate(DeviceMemory& memory, size_t bytes, void** host_out);
  // True when `p` lies in a managed block.
  bool contains(const void* p) const { return find(p) != nullptr; }
  // The device address that stands for managed host address `p` in a launch, after uploading its
  // block when the host holds the newer copy. The device then holds the newer copy.
  cudaError_t device_address_for_launch(DeviceMemory& memory, const void* p, const void** device);
  // Makes the host copy current (before the host reads or writes it through cudaMemcpy).
  cudaError_t to_host(DeviceMemory& memory, const void* p);
  // After the queue finished: every block the device may have written comes back.
  cudaError_t after_synchronize(DeviceMemory& memory);
  // Frees the block starting at `p`; false when `p` is not a managed block's start.
  bool release(DeviceMemory& memory, void* p, cudaError_t* result);
  // Forgets every block (the device side is already released, cudaDeviceReset).
  void clear();

 private:
  struct Block {
    char* host = nullptr;
    size_t bytes = 0;
    void* device = nullptr;
    bool device_newer = false;
  };
  Block* find(const void* p);
  const Block* find(const void* p) const;
  std::map<std::uintptr_t, Block> m_blocks;  // by host start address
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_MANAGED_MEMORY_H
