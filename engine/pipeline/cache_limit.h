// How big the cache folder's verify/ area may grow (verify_cap.h): GC2CL_CACHE_MAX, in bytes or
// with a K, M or G suffix (powers of 1024), default 512M. A value that is not such a size makes
// `gc2cl cache` a usage error; a translation then keeps the default (a cache setting never stops
// a translation).
#pragma once
#include <cstdint>
#include <string>

namespace gc2cl {

inline constexpr std::uint64_t k_default_cache_max = 512ull << 20;

struct CacheMax {
  std::uint64_t bytes = k_default_cache_max;
  std::string error;  // why GC2CL_CACHE_MAX was not used; "" when it was, or is unset
};

CacheMax cache_max_from_env();

// "1048576", "100K", "64m", "2G" (case-insensitive); false for anything else, 0 or an overflow.
bool parse_cache_size(const std::string& text, std::uint64_t* bytes);

// "0 B", "812 B", "1.5 KiB", "512.0 MiB": for people; exact counts are printed beside it.
std::string human_size(std::uint64_t bytes);

}  // namespace gc2cl
