#include "pipeline/cache_entries.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>

#include "file_bytes.h"
#include "pipeline/build_check.h"
#include "pipeline/cache_dir.h"
#include "pipeline/ruleset_validated.h"
#include "pipeline/translate.h"

namespace gc2cl {

namespace fs = std::filesystem;

namespace {

const char* suffix_of(CacheKind kind) {
  switch (kind) {
    case CacheKind::Ruleset: return ".bin";
    case CacheKind::Target: return ".profile";
    default: return "";
  }
}

bool hex16(const std::string& s, std::size_t at) {
  if (s.size() < at + 16) return false;
  for (std::size_t i = at; i < at + 16; ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(s[i])) || std::isupper(static_cast<unsigned char>(s[i]))) {
      return false;
    }
  }
  return true;
}

// A leftover's suffix: ".tmp-" or ".del-" and a process id.
bool leftover_suffix(const std::string& s) {
  if (s.size() < 6 || (s.compare(0, 5, ".tmp-") != 0 && s.compare(0, 5, ".del-") != 0)) return false;
  return s.find_first_not_of("0123456789", 5) == std::string::npos;
}

}  // namespace

const char* cache_kind_name(CacheKind kind) {
  switch (kind) {
    case CacheKind::Ruleset: return "ruleset";
    case CacheKind::RulesetValid: return "ruleset-valid";
    case CacheKind::Target: return "target";
    case CacheKind::Pch: return "pch";
  }
  return "";
}

std::uint64_t binary_owner() {
  static const std::uint64_t owner = binary_identity(fnv1a(k_fnv_offset, "gc2cl-cache-owner 1"));
  return owner;
}

std::uint64_t pch_owner(const std::string& helper_header_bytes) {
  return fnv1a(fnv1a(fnv1a(k_fnv_offset, "gc2cl-pch-owner 1"), gc2cl_version()), helper_header_bytes);
}

std::uint64_t current_owner(CacheKind kind) {
  if (kind != CacheKind::Pch) return binary_owner();
  std::string bytes;
  read_file(helper_runtime_dir("include") + "/opencl_helper.h", &bytes);
  return pch_owner(bytes);
}

std::string cache_entry_path(CacheKind kind, std::uint64_t owner, std::uint64_t key, const char* suffix) {
  const std::string dir = gc2cl_cache_dir();
  if (dir.empty()) return "";
  char hex[40];
  std::snprintf(hex, sizeof hex, "-%016llx-%016llx", static_cast<unsigned long long>(owner),
                static_cast<unsigned long long>(key));
  return (fs::path(dir) / (cache_kind_name(kind) + std::string(hex) + suffix)).string();
}

std::optional<CacheEntryName> parse_cache_entry_name(const std::string& name) {
  // "ruleset-valid-" first: "ruleset-" is its prefix too.
  for (CacheKind kind : {CacheKind::RulesetValid, CacheKind::Ruleset, CacheKind::Target, CacheKind::Pch}) {
    const std::string prefix = cache_kind_name(kind) + std::string("-");
    if (name.compare(0, prefix.size(), prefix) != 0 || !hex16(name, prefix.size())) continue;
    CacheEntryName out;
    out.kind = kind;
    std::size_t at = prefix.size() + 16;
    if (name.size() > at && name[at] == '-' && hex16(name, at + 1)) {  // owner, then key
      out.owner = std::strtoull(name.substr(prefix.size(), 16).c_str(), nullptr, 16);
      at += 17;
    }
    const std::string suffix = suffix_of(kind);
    if (name.compare(at, suffix.size(), suffix) != 0) return std::nullopt;
    at += suffix.size();
    if (at == name.size()) return out;
    if (!leftover_suffix(name.substr(at))) return std::nullopt;
    out.leftover = true;
    return out;
  }
  return std::nullopt;
}

std::uint64_t bytes_below(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (ec) return 0;
  if (fs::is_regular_file(st)) return fs::file_size(path, ec);
  if (!fs::is_directory(st)) return 0;
  std::uint64_t n = 0;
  for (fs::recursive_directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && !it->is_symlink(ec)) n += it->file_size(ec);
  }
  return n;
}

CacheTally remove_cache_entry(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (ec) return {};
  const std::uint64_t bytes = bytes_below(path);
  if (fs::is_directory(st)) {
    const std::string name = path.filename().string();
    fs::path aside = path;
    if (name.find(".del-") == std::string::npos) {
      aside = path.string() + ".del-" + std::to_string(getpid());
      fs::rename(path, aside, ec);
      if (ec) return {};  // gone already, or another run is removing it
    }
    fs::remove_all(aside, ec);
  } else if (!fs::remove(path, ec) || ec) {
    return {};
  }
  return {1, bytes};
}

bool abandoned_leftover(const fs::path& path) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) return false;
  if (path.filename().string().find(".del-") != std::string::npos) return true;  // half-removed
  // A write takes seconds at most (a PCH); an hour-old one is a run that died.
  return std::time(nullptr) - st.st_mtime > 3600;
}

CacheTally prune_other_owners(const std::string& dir, CacheKind kind, std::uint64_t owner,
                              long grace_seconds) {
  CacheTally freed;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::optional<CacheEntryName> name = parse_cache_entry_name(it->path().filename().string());
    if (!name || name->kind != kind || it->is_symlink(ec)) continue;
    bool stale = name->leftover ? abandoned_leftover(it->path()) : name->owner != owner;
    struct stat st {};
    if (stale && !name->leftover && grace_seconds > 0 && lstat(it->path().c_str(), &st) == 0 &&
        std::time(nullptr) - st.st_mtime < grace_seconds)
      stale = false;  // another build's, used lately
    if (stale) freed.add(remove_cache_entry(it->path()));
  }
  return freed;
}

void wrote_new_cache_entry(CacheKind kind, std::uint64_t owner) {
  static std::mutex mutex;
  static std::set<CacheKind> done;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!done.insert(kind).second) return;
  }
  const std::string dir = gc2cl_cache_dir();
  if (!dir.empty()) prune_other_owners(dir, kind, owner, 24 * 3600);
}

}  // namespace gc2cl
