// Verification results kept across runs, content-addressed the way ccache keeps compiles: an
// entry is found by a digest of its key (everything that decides a build's outcome) and used only
// when the key stored in it equals the asked one byte for byte, so a hit never rests on the
// digest alone. Lives in <gc2cl cache>/verify, capped least recently used first (verify_cap.h);
// GC2CL_VERIFY_CACHE=0 turns it off.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace gc2cl {

class VerifyCap;

class VerifyCache {
 public:
  // The cache under `cache_dir` ("" or GC2CL_VERIFY_CACHE=0: disabled, every lookup misses),
  // kept under `cap` bytes (default: GC2CL_CACHE_MAX, cache_limit.h).
  explicit VerifyCache(const std::string& cache_dir);
  VerifyCache(const std::string& cache_dir, std::uint64_t cap);
  bool enabled() const { return !m_dir.empty(); }
  // The value stored under exactly `key` in `kind` ("cl", "cpp"), if any; a hit marks the entry used.
  std::optional<std::string> lookup(const std::string& kind, const std::string& key) const;
  // Keeps `value` under `key` (replacing an entry of the same digest); false when it could not.
  bool store(const std::string& kind, const std::string& key, const std::string& value) const;

 private:
  std::string path_of(const std::string& kind, const std::string& key) const;
  std::string m_dir;
  std::shared_ptr<VerifyCap> m_cap;  // shared: the count is the run's, and store() is const
};

// Results a run took from the cache, counted from any thread.
struct CacheHits {
  std::atomic<int> cl{0}, cpp{0};
};

// GC2CL_VERIFY_CACHE is "0", "off" or "no".
bool verify_cache_disabled_by_env();

// A 128-bit non-cryptographic digest as 32 hex digits: names entries (whose keys are then
// compared whole) and stands for a header's bytes in a host-check manifest.
std::string digest128(const std::string& bytes);

}  // namespace gc2cl
