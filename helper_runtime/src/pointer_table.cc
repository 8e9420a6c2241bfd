#include "pointer_table.h"

namespace gc2cl {
namespace {
bool contains(const Allocation& a, uintptr_t address) {
  if (a.size == 0) return address == a.base;
  return address >= a.base && address - a.base < a.size;
}
}  // namespace

bool PointerTable::insert(uintptr_t base, size_t size, BufferHandle buffer) {
  if (base == 0) return false;
  const size_t extent = size == 0 ? 1 : size;
  if (base + extent < base) return false;  // wraps around
  auto next = m_allocations.lower_bound(base);
  if (next != m_allocations.end() && next->first < base + extent) return false;
  if (next != m_allocations.begin()) {
    const Allocation& prev = std::prev(next)->second;
    const size_t prev_extent = prev.size == 0 ? 1 : prev.size;
    if (prev.base + prev_extent > base) return false;
  }
  m_allocations.emplace_hint(next, base, Allocation{base, size, buffer});
  m_bytes += size;
  return true;
}

bool PointerTable::erase(uintptr_t base, Allocation* removed) {
  auto it = m_allocations.find(base);
  if (it == m_allocations.end()) return false;
  if (removed) *removed = it->second;
  if (m_last_hit == &it->second) m_last_hit = nullptr;
  m_bytes -= it->second.size;
  m_allocations.erase(it);
  return true;
}

const Allocation* PointerTable::find(uintptr_t address) const {
  if (m_last_hit && contains(*m_last_hit, address)) return m_last_hit;
  auto it = m_allocations.upper_bound(address);
  if (it == m_allocations.begin()) return nullptr;
  const Allocation& a = std::prev(it)->second;
  if (!contains(a, address)) return nullptr;
  m_last_hit = &a;
  return &a;
}

RangeStatus PointerTable::find_range(uintptr_t address, size_t count, const Allocation** allocation,
                                     size_t* offset) const {
  const Allocation* a = find(address);
  if (!a) return RangeStatus::unknown_address;
  const size_t off = address - a->base;
  if (count > a->size - off) return RangeStatus::out_of_range;  // off <= size, no wrap
  if (allocation) *allocation = a;
  if (offset) *offset = off;
  return RangeStatus::ok;
}

void PointerTable::clear() {
  m_allocations.clear();
  m_bytes = 0;
  m_last_hit = nullptr;
}

}  // namespace gc2cl
