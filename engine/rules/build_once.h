// BuildOnce: std::call_once without its cost on first use. glibc's pthread_once makes a futex
// system call each time a flag completes, and a small translation builds ~100 regexes (one
// call each, ~2% of its time on a paravirtualised machine); an uncontended mutex makes none.
// As with call_once, a builder that throws leaves the flag unset for the next caller.
#pragma once
#include <atomic>
#include <mutex>

namespace gc2cl {

class BuildOnce {
 public:
  template <class Build>
  void run(Build&& build) const {
    if (m_done.load(std::memory_order_acquire)) return;
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_done.load(std::memory_order_relaxed)) return;
    build();
    m_done.store(true, std::memory_order_release);
  }
  // Whether a build has finished (what it wrote is then visible to the caller).
  bool done() const { return m_done.load(std::memory_order_acquire); }

 private:
  mutable std::atomic<bool> m_done{false};
  mutable std::mutex m_mutex;
};

}  // namespace gc2cl
