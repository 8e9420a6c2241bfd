#include "pipeline/verify_cache.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "file_bytes.h"
#include "pipeline/cache_dir.h"
#include "pipeline/cache_limit.h"
#include "pipeline/verify_cap.h"

namespace gc2cl {

namespace {
constexpr const char* k_magic = "gc2cl-verify-entry 1\n";
}  // namespace

bool verify_cache_disabled_by_env() {
  const char* v = std::getenv("GC2CL_VERIFY_CACHE");
  return v != nullptr && (std::strcmp(v, "0") == 0 || std::strcmp(v, "off") == 0 ||
                          std::strcmp(v, "no") == 0);
}

std::string digest128(const std::string& bytes) {
  // Two 64-bit lanes fed a word at a time with murmur-style mixing: headers are hashed on every
  // cached host check, and a byte-at-a-time FNV over them cost more than the rest of the run.
  auto mix = [](std::uint64_t h) {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    return h ^ (h >> 33);
  };
  std::uint64_t a = 0x9e3779b97f4a7c15ull ^ bytes.size(), b = 0x6c62272e07bb0142ull + bytes.size();
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes.data() + i, 8);
    a = (a ^ w) * 0x87c37b91114253d5ull;
    a = (a << 31) | (a >> 33);
    b = (b + w) * 0x4cf5ad432745937full;
    b ^= b >> 29;
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, bytes.data() + i, bytes.size() - i);
  a = mix(a ^ tail ^ b);
  b = mix(b + tail + a);
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return out;
}

VerifyCache::VerifyCache(const std::string& cache_dir) : VerifyCache(cache_dir, cache_max_from_env().bytes) {}

VerifyCache::VerifyCache(const std::string& cache_dir, std::uint64_t cap) {
  if (cache_dir.empty() || verify_cache_disabled_by_env()) return;
  m_dir = cache_dir + "/verify";
  m_cap = std::make_shared<VerifyCap>(m_dir, cap);
}

std::string VerifyCache::path_of(const std::string& kind, const std::string& key) const {
  return m_dir + "/" + kind + "/" + digest128(key);
}

// Entry: magic, the key's length in decimal, '\n', the key, then the value.
std::optional<std::string> VerifyCache::lookup(const std::string& kind, const std::string& key) const {
  if (!enabled()) return std::nullopt;
  std::string bytes;
  const std::string path = path_of(kind, key);
  if (!read_file(path, &bytes)) return std::nullopt;
  const std::size_t magic = std::strlen(k_magic);
  if (bytes.compare(0, magic, k_magic) != 0) return std::nullopt;
  const std::size_t nl = bytes.find('\n', magic);
  if (nl == std::string::npos) return std::nullopt;
  const std::string length = bytes.substr(magic, nl - magic);
  if (length.empty() || length.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const std::size_t n = std::strtoull(length.c_str(), nullptr, 10);
  if (bytes.size() - nl - 1 < n || bytes.compare(nl + 1, n, key) != 0) return std::nullopt;
  touch_verify_entry(path);
  return bytes.substr(nl + 1 + n);
}

bool VerifyCache::store(const std::string& kind, const std::string& key, const std::string& value) const {
  if (!enabled()) return false;
  const std::string bytes = k_magic + std::to_string(key.size()) + "\n" + key + value;
  if (!write_cache_file(path_of(kind, key), bytes)) return false;
  m_cap->added(bytes.size());
  return true;
}

}  // namespace gc2cl
