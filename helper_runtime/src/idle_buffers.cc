#include "idle_buffers.h"

namespace gc2cl {

BufferHandle IdleBuffers::take(size_t bytes) {
  for (auto it = m_idle.begin(); it != m_idle.end(); ++it) {
    if (it->first == bytes) {
      BufferHandle b = it->second;
      m_bytes -= bytes;
      m_idle.erase(it);
      return b;
    }
  }
  return nullptr;
}

void IdleBuffers::put(size_t bytes, BufferHandle buffer, std::vector<BufferHandle>* evicted) {
  if (bytes > m_capacity) {
    evicted->push_back(buffer);
    return;
  }
  m_idle.emplace_front(bytes, buffer);
  m_bytes += bytes;
  while (m_bytes > m_capacity) {
    m_bytes -= m_idle.back().first;
    evicted->push_back(m_idle.back().second);
    m_idle.pop_back();
  }
}

void IdleBuffers::drain(std::vector<BufferHandle>* all) {
  for (auto& idle : m_idle) all->push_back(idle.second);
  m_idle.clear();
  m_bytes = 0;
}

}  // namespace gc2cl
