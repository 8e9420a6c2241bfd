#include "address_space.h"

#include <sys/mman.h>

namespace gc2cl {

AddressSpace::AddressSpace(size_t bytes) {
  for (size_t size = bytes; size >= (size_t(1) << 24); size /= 4) {
    void* p = mmap(nullptr, size, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p != MAP_FAILED) {
      m_base = reinterpret_cast<uintptr_t>(p);
      m_size = size;
      // Start one alignment unit in, so no device pointer equals the mapping's first byte.
      m_next = m_base + k_alignment;
      return;
    }
  }
}

AddressSpace::~AddressSpace() {
  if (m_base) munmap(reinterpret_cast<void*>(m_base), m_size);
}

uintptr_t AddressSpace::take(size_t bytes) {
  if (!m_base) return 0;
  const uintptr_t end = m_base + m_size;
  const uintptr_t start = m_next;
  if (start >= end) return 0;
  // Reserve at least one alignment unit even for 0 bytes, plus one unit of gap.
  const size_t span = ((bytes + k_alignment - 1) / k_alignment + 1) * k_alignment;
  if (bytes > end - start || span > end - start) return 0;
  m_next = start + span;
  return start;
}

}  // namespace gc2cl
