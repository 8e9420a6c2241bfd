// The verify/ area (verify_cache.h) kept under a cap (cache_limit.h), least recently used first:
// a hit touches its entry's mtime, so an entry's mtime is its last use. A run lists the area once,
// at its first write, then counts what it writes; past the cap it removes the oldest entries down
// to 90% of it, so that the next few writes prune nothing. Runs beside each other each count
// their own writes: the area can exceed the cap by what they write at once, never for long.
#pragma once
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "pipeline/cache_entries.h"

namespace gc2cl {

// The entries below `verify_dir` (verify/<kind>/<32 hex digits>), leftovers of writes included.
CacheTally verify_area_tally(const std::string& verify_dir);

// Removes abandoned leftovers, then the least recently used entries until at most `target`
// bytes remain. Returns what remains; `removed` (if given) gets what went.
CacheTally prune_verify_area(const std::string& verify_dir, std::uint64_t target,
                             CacheTally* removed = nullptr);

// Marks an entry used now (its mtime), for the LRU order.
void touch_verify_entry(const std::string& path);

// One run's count of the verify area. Safe from several threads.
class VerifyCap {
 public:
  VerifyCap(std::string verify_dir, std::uint64_t cap) : m_dir(std::move(verify_dir)), m_cap(cap) {}
  // After a store of `bytes`: prunes when the area is now over the cap.
  void added(std::uint64_t bytes);
  std::uint64_t cap() const { return m_cap; }

 private:
  std::string m_dir;
  std::uint64_t m_cap;
  std::mutex m_mutex;
  std::optional<std::uint64_t> m_bytes;  // the area's size as this run knows it
};

}  // namespace gc2cl
