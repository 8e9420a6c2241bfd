// Test support for the cache folder's tests: GC2CL_CACHE_DIR pointed at a fresh folder for one
// test, and restored after it.
#pragma once
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace gc2cl {

class ScopedCacheDir {
 public:
  ScopedCacheDir()
      : m_dir(std::filesystem::temp_directory_path() / ("gc2cl-cache-test-" + std::to_string(getpid()))) {
    std::filesystem::remove_all(m_dir);
    const char* old = std::getenv("GC2CL_CACHE_DIR");
    m_had = old != nullptr;
    if (m_had) m_old = old;
    setenv("GC2CL_CACHE_DIR", m_dir.c_str(), 1);
  }
  ~ScopedCacheDir() {
    if (m_had) setenv("GC2CL_CACHE_DIR", m_old.c_str(), 1);
    else unsetenv("GC2CL_CACHE_DIR");
    std::filesystem::remove_all(m_dir);
  }
  ScopedCacheDir(const ScopedCacheDir&) = delete;
  ScopedCacheDir& operator=(const ScopedCacheDir&) = delete;

  // The entries whose name ends in `extension` (parsed rulesets: ".bin"; target profiles:
  // ".profile"); the validated-ruleset markers are neither.
  std::size_t entries(const std::string& extension = ".bin") const {
    std::size_t n = 0;
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(m_dir, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
      n += it->path().extension() == extension;
    }
    return n;
  }
  const std::filesystem::path& dir() const { return m_dir; }

 private:
  std::filesystem::path m_dir;
  bool m_had = false;
  std::string m_old;
};

}  // namespace gc2cl
