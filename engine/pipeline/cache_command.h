// `gc2cl cache info|prune|clear`: the cache folder (cache_dir.h) shown, pruned by the rules a run
// applies as it writes (cache_entries.h, verify_cap.h), or emptied of what gc2cl put there. Only
// names gc2cl writes are touched; other files, and symlinks (never followed), are left alone.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/translate.h"

namespace gc2cl {

// What `cache info` shows, as data (also for `gc2cl doctor --json`).
struct CacheAreaInfo {
  std::string name;                  // "rulesets", ..., "verify"
  std::uint64_t entries = 0, bytes = 0;
  std::uint64_t foreign_entries = 0; // of other gc2cl binaries or versions
};
struct CacheInfo {
  std::string dir;                   // "" when there is no cache folder
  std::vector<CacheAreaInfo> areas;  // the kinds of cache_entries.h, then verify
  std::uint64_t cap = 0;
};
CacheInfo cache_info(std::uint64_t cap);

// `action`: "info", "prune" or "clear"; `cap`: the verify area's cap (cache_limit.h).
CommandResult run_cache(const std::string& action, std::uint64_t cap);

}  // namespace gc2cl
