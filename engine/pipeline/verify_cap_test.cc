// The verify area is capped least recently used first: a hit makes an entry recent, the oldest
// go first, and the area stays under the cap however many results a run stores.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "pipeline/scoped_cache_dir_for_test.h"
#include "pipeline/verify_cache.h"
#include "pipeline/verify_cap.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

// An entry of `bytes` bytes last used `age` hours ago.
fs::path entry(const fs::path& verify, const std::string& kind, char c, int bytes, int age) {
  const fs::path p = verify / kind / std::string(32, c);
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << std::string(bytes, 'v');
  fs::last_write_time(p, fs::file_time_type::clock::now() - std::chrono::hours(age));
  return p;
}

TEST_CASE("the least recently used entries go first", "[cache]") {
  ScopedCacheDir cache;
  const fs::path v = cache.dir() / "verify";
  const fs::path a = entry(v, "cl", 'a', 100, 5), b = entry(v, "cpp", 'b', 100, 4),
                 c = entry(v, "cl", 'c', 100, 3), d = entry(v, "cpp", 'd', 100, 2);
  std::ofstream(v / "cl" / "README") << "not gc2cl's";
  touch_verify_entry(a.string());  // used now: the most recent
  CHECK(verify_area_tally(v.string()).bytes == 400);
  CacheTally removed;
  const CacheTally left = prune_verify_area(v.string(), 250, &removed);
  CHECK(removed.entries == 2);
  CHECK(left.entries == 2);
  CHECK(left.bytes == 200);
  CHECK_FALSE(fs::exists(b));
  CHECK_FALSE(fs::exists(c));
  CHECK(fs::exists(a));
  CHECK(fs::exists(d));
  CHECK(fs::exists(v / "cl" / "README"));
}

TEST_CASE("a hit makes an entry recent", "[cache]") {
  ScopedCacheDir cache;
  const VerifyCache vc(cache.dir().string(), 1 << 20);
  REQUIRE(vc.store("cl", "old key", "old value"));
  REQUIRE(vc.store("cl", "new key", "new value"));
  const fs::path v = cache.dir() / "verify";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(v / "cl")) files.push_back(e.path());
  REQUIRE(files.size() == 2);
  for (const fs::path& f : files) {
    fs::last_write_time(f, fs::file_time_type::clock::now() - std::chrono::hours(1));
  }
  REQUIRE(vc.lookup("cl", "old key"));  // "old key" is now the most recent
  prune_verify_area(v.string(), verify_area_tally(v.string()).bytes - 1);
  CHECK(vc.lookup("cl", "old key") == std::optional<std::string>("old value"));
  CHECK_FALSE(vc.lookup("cl", "new key"));
}

TEST_CASE("stores keep the verify area under its cap", "[cache]") {
  ScopedCacheDir cache;
  const std::uint64_t cap = 10000;
  const VerifyCache vc(cache.dir().string(), cap);
  const std::string value(900, 'r');
  // File times tick in jiffies: each entry is given its own second, in the order stored.
  const auto base = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (int i = 0; i < 60; ++i) {
    const std::string kind = i % 2 ? "cl" : "cpp", key = "key " + std::to_string(i);
    REQUIRE(vc.store(kind, key, value));
    const fs::path p = cache.dir() / "verify" / kind / digest128(key);
    if (fs::exists(p)) fs::last_write_time(p, base + std::chrono::seconds(i));
    CHECK(verify_area_tally((cache.dir() / "verify").string()).bytes <= cap);
  }
  // The last stores are kept; the first went.
  CHECK(vc.lookup("cl", "key 59"));
  CHECK_FALSE(vc.lookup("cpp", "key 0"));
  CHECK(verify_area_tally((cache.dir() / "verify").string()).entries >= 5);
}

}  // namespace
}  // namespace gc2cl
