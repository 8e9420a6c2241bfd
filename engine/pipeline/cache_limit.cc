#include "pipeline/cache_limit.h"

#include <cstdio>
#include <cstdlib>

namespace gc2cl {

bool parse_cache_size(const std::string& text, std::uint64_t* bytes) {
  std::size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  if (digits == 0 || digits > 19 || text.size() - digits > 1) return false;
  int shift = 0;
  if (digits < text.size()) {
    switch (text[digits]) {
      case 'K': case 'k': shift = 10; break;
      case 'M': case 'm': shift = 20; break;
      case 'G': case 'g': shift = 30; break;
      default: return false;
    }
  }
  const std::uint64_t n = std::strtoull(text.substr(0, digits).c_str(), nullptr, 10);
  if (n == 0 || n > (~0ull >> shift)) return false;
  *bytes = n << shift;
  return true;
}

CacheMax cache_max_from_env() {
  CacheMax max;
  const char* v = std::getenv("GC2CL_CACHE_MAX");
  if (v == nullptr || *v == '\0') return max;
  if (!parse_cache_size(v, &max.bytes)) {
    max.bytes = k_default_cache_max;
    max.error = std::string("GC2CL_CACHE_MAX='") + v +
                "' is not a size (bytes, or a number with K, M or G, e.g. 512M)";
  }
  return max;
}

std::string human_size(std::uint64_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " B";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(bytes) / 1024;
  int u = 0;
  while (v >= 1024 && u < 3) {
    v /= 1024;
    ++u;
  }
  char out[32];
  std::snprintf(out, sizeof out, "%.1f %s", v, units[u]);
  return out;
}

}  // namespace gc2cl
