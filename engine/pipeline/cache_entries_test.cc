// Entries of other gc2cl binaries or versions (another owner in the name, or none) are pruned;
// the running binary's own, other files and symlinks stay; leftovers go once abandoned.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "pipeline/cache_entries.h"
#include "pipeline/ruleset_cache.h"
#include "pipeline/scoped_cache_dir_for_test.h"
#include "pipeline/translate.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& bytes = "x") {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
}

TEST_CASE("cache entry names say their kind and owner", "[cache]") {
  const auto valid = parse_cache_entry_name("ruleset-valid-00000000000000ab-0123456789abcdef");
  REQUIRE(valid);
  CHECK(valid->kind == CacheKind::RulesetValid);
  CHECK(valid->owner == std::optional<std::uint64_t>(0xab));
  CHECK_FALSE(valid->leftover);
  const auto legacy = parse_cache_entry_name("ruleset-0123456789abcdef.bin");
  REQUIRE(legacy);
  CHECK(legacy->kind == CacheKind::Ruleset);
  CHECK_FALSE(legacy->owner);
  const auto tmp = parse_cache_entry_name("target-00000000000000ab-0123456789abcdef.profile.tmp-4242");
  REQUIRE(tmp);
  CHECK(tmp->leftover);
  CHECK(parse_cache_entry_name("pch-19c94e3659913a64"));
  for (const char* other : {"verify", "notes.txt", "ruleset-xyz.bin", "ruleset-0123456789abcdef",
                            "target-0123456789abcdef.profile.bak", "pch-0123456789ABCDEF"}) {
    INFO(other);
    CHECK_FALSE(parse_cache_entry_name(other));
  }
}

TEST_CASE("other owners' entries are pruned, the running binary's stay", "[cache]") {
  ScopedCacheDir cache;
  const fs::path d = cache.dir();
  // The running binary's parsed ruleset, as a translation writes it.
  REQUIRE(load_ruleset_cached(builtin_ruleset_dir(), {}, true).ok());
  REQUIRE(cache.entries() == 1);
  const std::string mine = cache_entry_path(CacheKind::Ruleset, binary_owner(), 7, ".bin");
  write(mine);
  const std::string theirs = cache_entry_path(CacheKind::Ruleset, binary_owner() ^ 1, 7, ".bin");
  write(theirs);
  write(d / "ruleset-0123456789abcdef.bin");                              // before owners
  write(d / "target-0123456789abcdef.profile");                           // another kind
  write(d / "notes.txt");                                                 // not gc2cl's
  const fs::path fresh_tmp = mine + ".tmp-99999";                         // a write under way
  write(fresh_tmp);
  const fs::path old_tmp = theirs + ".tmp-99998";                         // a run that died
  write(old_tmp);
  fs::last_write_time(old_tmp, fs::file_time_type::clock::now() - std::chrono::hours(2));
  fs::create_directories(d / "elsewhere");
  write(d / "elsewhere" / "kept.bin");
  fs::create_symlink(d / "elsewhere", d / "ruleset-1111111111111111.bin");  // never followed

  const CacheTally freed = prune_other_owners(d.string(), CacheKind::Ruleset, binary_owner());
  CHECK(freed.entries == 3);  // theirs, the legacy one, the old leftover
  CHECK_FALSE(fs::exists(theirs));
  CHECK_FALSE(fs::exists(d / "ruleset-0123456789abcdef.bin"));
  CHECK_FALSE(fs::exists(old_tmp));
  CHECK(fs::exists(mine));
  CHECK(fs::exists(fresh_tmp));
  CHECK(cache.entries() == 3);  // the translation's entry, `mine` and the symlink
  CHECK(fs::exists(d / "target-0123456789abcdef.profile"));
  CHECK(fs::exists(d / "notes.txt"));
  CHECK(fs::is_symlink(d / "ruleset-1111111111111111.bin"));
  CHECK(fs::exists(d / "elsewhere" / "kept.bin"));
  // The running binary's entry still loads.
  CHECK(load_ruleset_cached(builtin_ruleset_dir(), {}, true).ok());
}

TEST_CASE("another version's PCH folder goes whole, this one's stays", "[cache]") {
  ScopedCacheDir cache;
  const std::uint64_t owner = pch_owner("// helper v2\n");
  CHECK(owner != pch_owner("// helper v1\n"));
  const fs::path mine = cache_entry_path(CacheKind::Pch, owner, 1);
  const fs::path theirs = cache_entry_path(CacheKind::Pch, pch_owner("// helper v1\n"), 1);
  write(mine / "opencl_helper.h.gch", std::string(1000, 'p'));
  write(theirs / "opencl_helper.h.gch", std::string(3000, 'p'));
  const CacheTally freed = prune_other_owners(cache.dir().string(), CacheKind::Pch, owner);
  CHECK(freed.entries == 1);
  CHECK(freed.bytes == 3000);
  CHECK_FALSE(fs::exists(theirs));
  CHECK(fs::is_regular_file(mine / "opencl_helper.h.gch"));
  // Nothing renamed aside is left behind.
  std::size_t names = 0;
  for (const auto& e : fs::directory_iterator(cache.dir())) names += e.path() != mine;
  CHECK(names == 0);
}

TEST_CASE("with a grace period, another binary's recent entry stays and an old one goes", "[cache]") {
  ScopedCacheDir cache;
  const fs::path d = cache.dir();
  const fs::path recent = cache_entry_path(CacheKind::Target, binary_owner() ^ 1, 3, ".profile");
  const fs::path old = cache_entry_path(CacheKind::Target, binary_owner() ^ 2, 3, ".profile");
  write(recent);
  write(old);
  fs::last_write_time(old, fs::file_time_type::clock::now() - std::chrono::hours(30));
  const CacheTally freed = prune_other_owners(d.string(), CacheKind::Target, binary_owner(), 24 * 3600);
  CHECK(freed.entries == 1);
  CHECK(fs::exists(recent));
  CHECK_FALSE(fs::exists(old));
  // Without one (gc2cl cache prune), the recent one goes too.
  CHECK(prune_other_owners(d.string(), CacheKind::Target, binary_owner()).entries == 1);
  CHECK_FALSE(fs::exists(recent));
}

}  // namespace
}  // namespace gc2cl
