// The folder where gc2cl keeps what it may reuse across runs (a precompiled helper header, the
// parsed built-in ruleset): $GC2CL_CACHE_DIR, else $XDG_CACHE_HOME/gc2cl, else $HOME/.cache/gc2cl;
// "" when none is set (nothing is cached). Everything in it can be deleted at any time; its
// entries' names and pruning: cache_entries.h, verify_cap.h.
#pragma once
#include <cstdint>
#include <string>

namespace gc2cl {

std::string gc2cl_cache_dir();

// FNV-1a over `bytes`, continuing from `h`, then a separator (so that ("ab","c") != ("a","bc")).
std::uint64_t fnv1a(std::uint64_t h, const std::string& bytes);
inline constexpr std::uint64_t k_fnv_offset = 14695981039346656037ull;

// Writes `bytes` to `path` through a temporary file of this process renamed into place, so that
// a run beside this one never reads half a file. False when it could not.
bool write_cache_file(const std::string& path, const std::string& bytes);

}  // namespace gc2cl
