// GC2CL_CACHE_MAX: bytes or K/M/G (powers of 1024); anything else is refused, and the env reader
// then says why and keeps the default.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "pipeline/cache_limit.h"

namespace gc2cl {
namespace {

TEST_CASE("cache sizes are bytes or K, M, G", "[cache]") {
  std::uint64_t n = 0;
  CHECK((parse_cache_size("1048576", &n) && n == 1048576));
  CHECK((parse_cache_size("100K", &n) && n == 102400));
  CHECK((parse_cache_size("64m", &n) && n == 64ull << 20));
  CHECK((parse_cache_size("2G", &n) && n == 2ull << 30));
  for (const char* bad : {"", "0", "0M", "12X", "1.5G", "-1", "10KB", "M", " 5", "99999999999999999999",
                          "17179869184G"}) {
    INFO(bad);
    CHECK_FALSE(parse_cache_size(bad, &n));
  }
}

TEST_CASE("a bad GC2CL_CACHE_MAX is reported and the default kept", "[cache]") {
  const char* old = std::getenv("GC2CL_CACHE_MAX");
  const std::string saved = old != nullptr ? old : "";
  setenv("GC2CL_CACHE_MAX", "lots", 1);
  const CacheMax bad = cache_max_from_env();
  CHECK(bad.bytes == k_default_cache_max);
  CHECK(bad.error.find("GC2CL_CACHE_MAX='lots' is not a size") != std::string::npos);
  setenv("GC2CL_CACHE_MAX", "3M", 1);
  const CacheMax good = cache_max_from_env();
  CHECK(good.bytes == 3ull << 20);
  CHECK(good.error.empty());
  unsetenv("GC2CL_CACHE_MAX");
  CHECK(cache_max_from_env().bytes == 512ull << 20);
  if (old != nullptr) setenv("GC2CL_CACHE_MAX", saved.c_str(), 1);
}

TEST_CASE("sizes for people", "[cache]") {
  CHECK(human_size(0) == "0 B");
  CHECK(human_size(1023) == "1023 B");
  CHECK(human_size(1536) == "1.5 KiB");
  CHECK(human_size(512ull << 20) == "512.0 MiB");
}

}  // namespace
}  // namespace gc2cl
