#include "pipeline/ruleset_validated.h"

#include <dlfcn.h>
#include <sys/stat.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <re2/re2.h>

#include "pipeline/cache_dir.h"
#include "pipeline/cache_entries.h"
#include "pipeline/translate.h"

namespace gc2cl {

namespace fs = std::filesystem;

namespace {

constexpr const char* k_marker_format = "gc2cl-ruleset-validated 1";

// stat() follows symlinks (/proc/self/exe, libre2.so.9): the facts are the real file's. No
// canonical path: resolving one costs a readlink per path component.
std::uint64_t file_identity(std::uint64_t h, const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return fnv1a(h, path + " (no stat)");
  const std::string facts = std::to_string(st.st_dev) + " " + std::to_string(st.st_ino) + " " +
                            std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
                            std::to_string(st.st_mtim.tv_nsec);
  return fnv1a(fnv1a(h, path), facts);
}

}  // namespace

std::uint64_t binary_identity(std::uint64_t h) {
  h = fnv1a(h, gc2cl_version());
  h = file_identity(h, "/proc/self/exe");
  // The RE2 library this process runs with (the binary itself when RE2 is linked in statically).
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&RE2::QuoteMeta), &info) != 0 && info.dli_fname != nullptr) {
    h = file_identity(h, info.dli_fname);
  } else {
    h = fnv1a(h, "re2: unknown");
  }
  return h;
}

std::string validated_marker_path(std::uint64_t ruleset_key) {
  const char* lazy = std::getenv("GC2CL_LAZY_RULES");
  if (lazy != nullptr && std::strcmp(lazy, "0") == 0) return "";
  const std::uint64_t h = binary_identity(fnv1a(fnv1a(k_fnv_offset, k_marker_format), std::to_string(ruleset_key)));
  return cache_entry_path(CacheKind::RulesetValid, binary_owner(), h);
}

bool validated_marker_present(const std::string& path) {
  std::error_code ec;
  return !path.empty() && fs::is_regular_file(path, ec);
}

void write_validated_marker(const std::string& path) {
  if (!path.empty() && write_cache_file(path, std::string(k_marker_format) + "\n")) {
    wrote_new_cache_entry(CacheKind::RulesetValid, binary_owner());
  }
}

}  // namespace gc2cl
