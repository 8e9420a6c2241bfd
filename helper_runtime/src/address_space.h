// A reserved, never-accessible range of host address space that device "pointers" are handed out
// from, so a stray host dereference of a device pointer faults instead of corrupting memory.
#ifndef GC2CL_RUNTIME_ADDRESS_SPACE_H
#define GC2CL_RUNTIME_ADDRESS_SPACE_H

#include <cstddef>
#include <cstdint>

namespace gc2cl {

class AddressSpace {
 public:
  static constexpr size_t k_alignment = 256;  // as cudaMalloc: every allocation 256-byte aligned
  // Reserves `bytes` of address space (PROT_NONE); falls back to smaller sizes if refused.
  explicit AddressSpace(size_t bytes = size_t(1) << 36);
  ~AddressSpace();
  AddressSpace(const AddressSpace&) = delete;
  AddressSpace& operator=(const AddressSpace&) = delete;

  bool ok() const { return m_base != 0; }
  // A fresh aligned address for `bytes` (never handed out before, with a gap after the previous
  // one so a one-past-the-end pointer never names the next allocation); 0 when exhausted.
  uintptr_t take(size_t bytes);
  bool contains(uintptr_t address) const { return address >= m_base && address - m_base < m_size; }
  size_t reserved() const { return m_size; }
  size_t used() const { return m_next - m_base; }

 private:
  uintptr_t m_base = 0;
  size_t m_size = 0;
  uintptr_t m_next = 0;
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_ADDRESS_SPACE_H
