// The cache folder's own entries (cache_dir.h), named <kind>-<owner>-<key><suffix>: `owner`
// (16 hex digits) says which gc2cl can use the entry, so that entries of other gc2cl binaries or
// versions are found by their name alone and pruned when this run writes a new entry of the
// kind (once per run and kind), never one of the running binary's own. A name with no owner is
// from a gc2cl older than owners: it is another binary's too.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace gc2cl {

enum class CacheKind { Ruleset, RulesetValid, Target, Pch };
inline constexpr CacheKind k_cache_kinds[] = {CacheKind::Ruleset, CacheKind::RulesetValid,
                                              CacheKind::Target, CacheKind::Pch};
const char* cache_kind_name(CacheKind kind);

// The owner of what the running binary writes. Parsed rulesets, target profiles and validated-
// ruleset markers hold this build's struct layouts and vouch for its RE2: the binary's identity
// (ruleset_validated.h). A PCH depends on the helper header it was made from (and the compiler,
// which its key covers): the version and that header's bytes.
std::uint64_t binary_owner();
std::uint64_t pch_owner(const std::string& helper_header_bytes);
std::uint64_t current_owner(CacheKind kind);  // the PCH's from the helper header this binary uses

// The cache folder's entry for `key`; "" when nothing is cached.
std::string cache_entry_path(CacheKind kind, std::uint64_t owner, std::uint64_t key,
                             const char* suffix = "");

struct CacheEntryName {
  CacheKind kind = CacheKind::Ruleset;
  std::optional<std::uint64_t> owner;  // none: named by a gc2cl older than owners
  bool leftover = false;  // "<entry>.tmp-PID" (a write) or "<entry>.del-PID" (a removal)
};
// What a top-level name is; nullopt for a name gc2cl does not write.
std::optional<CacheEntryName> parse_cache_entry_name(const std::string& name);

struct CacheTally {
  std::size_t entries = 0;
  std::uint64_t bytes = 0;
  void add(const CacheTally& t) {
    entries += t.entries;
    bytes += t.bytes;
  }
};

// The bytes of a file, or of the files below a folder; symlinks count as nothing and are not
// followed.
std::uint64_t bytes_below(const std::filesystem::path& path);

// Removes one entry: a file by unlink (a reader holding it open still reads all of it), a folder
// (a PCH) renamed aside first, so that no reader ever finds it half-removed. What it freed.
CacheTally remove_cache_entry(const std::filesystem::path& path);

// True for a leftover (".tmp-PID", ".del-PID") old enough that no live run is still writing it.
bool abandoned_leftover(const std::filesystem::path& path);

// Removes the `kind` entries in `dir` that `owner` does not own, and abandoned leftovers of
// the kind; another owner's entry written less than `grace_seconds` ago is kept. What it freed.
CacheTally prune_other_owners(const std::string& dir, CacheKind kind, std::uint64_t owner,
                              long grace_seconds = 0);

// After this run wrote a new `kind` entry: prune_other_owners on the cache folder, at most once
// per process and kind (the folder is listed once, not at every write). Entries other binaries
// wrote in the last day stay, so that two builds used in turn (a release and a sanitizer build)
// do not delete each other's at every run; `gc2cl cache prune` has no such grace.
void wrote_new_cache_entry(CacheKind kind, std::uint64_t owner);

}  // namespace gc2cl
