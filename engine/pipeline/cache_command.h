// `gc2cl cache info|prune|clear`: the cache folder (cache_dir.h) shown, pruned by the rules a run
// applies as it writes (cache_entries.h, verify_cap.h), or emptied of what gc2cl put there. Only
// names gc2cl writes are touched; other files, and symlinks (never followed), are left alone.
#pragma once
#include <cstdint>
#include <string>

#include "pipeline/translate.h"

namespace gc2cl {

// `action`: "info", "prune" or "clear"; `cap`: the verify area's cap (cache_limit.h).
CommandResult run_cache(const std::string& action, std::uint64_t cap);

}  // namespace gc2cl
