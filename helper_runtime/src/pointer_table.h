// The range table behind device "pointers": maps any address inside a live allocation to the
// allocation (its backing buffer handle) and the offset within it. Pure C++, no OpenCL.
#ifndef GC2CL_RUNTIME_POINTER_TABLE_H
#define GC2CL_RUNTIME_POINTER_TABLE_H

#include <cstddef>
#include <cstdint>
#include <map>

namespace gc2cl {

// Opaque backend buffer (a cl_mem for the OpenCL backend; anything for a fake).
using BufferHandle = void*;

struct Allocation {
  uintptr_t base = 0;
  size_t size = 0;
  BufferHandle buffer = nullptr;
};

enum class RangeStatus { ok, unknown_address, out_of_range };

class PointerTable {
 public:
  // False (and nothing inserted) if [base, base + size) overlaps a live allocation or base is 0.
  bool insert(uintptr_t base, size_t size, BufferHandle buffer);
  // Removes the allocation that starts exactly at `base`; false if there is none.
  bool erase(uintptr_t base, Allocation* removed);
  // The allocation containing `address` (base <= address < base + size; a 0-byte allocation
  // contains only its base), or nullptr.
  const Allocation* find(uintptr_t address) const;
  // Checks that [address, address + count) lies inside one allocation; fills *allocation and
  // *offset on success. count 0 needs only a known address.
  RangeStatus find_range(uintptr_t address, size_t count, const Allocation** allocation,
                         size_t* offset) const;
  size_t size() const { return m_allocations.size(); }
  size_t bytes_in_use() const { return m_bytes; }
  template <typename F>
  void for_each(F&& f) const {
    for (const auto& entry : m_allocations) f(entry.second);
  }
  void clear();

 private:
  std::map<uintptr_t, Allocation> m_allocations;  // keyed by base
  size_t m_bytes = 0;
  mutable const Allocation* m_last_hit = nullptr;  // launches resolve the same few buffers
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_POINTER_TABLE_H
