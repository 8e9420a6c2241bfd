#include "pipeline/verify_cap.h"

#include <fcntl.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <tuple>
#include <vector>

namespace gc2cl {

namespace fs = std::filesystem;

namespace {

bool hex32(const std::string& s) {
  if (s.size() != 32) return false;
  return s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

struct Entry {
  struct timespec used {};
  std::uint64_t bytes = 0;
  fs::path path;
  bool leftover = false;
};

// verify/<kind>/<digest> and <digest>.tmp-PID; symlinks, and anything gc2cl does not write, are
// left alone and not followed.
std::vector<Entry> entries_below(const std::string& verify_dir) {
  std::vector<Entry> out;
  std::error_code ec;
  for (fs::directory_iterator kinds(verify_dir, ec), end; !ec && kinds != end; kinds.increment(ec)) {
    std::error_code kc;
    if (kinds->is_symlink(kc) || !kinds->is_directory(kc)) continue;
    for (fs::directory_iterator it(kinds->path(), kc); !kc && it != end; it.increment(kc)) {
      const std::string name = it->path().filename().string();
      const std::size_t tmp = name.find(".tmp-");
      const bool leftover = tmp == 32 && hex32(name.substr(0, 32)) &&
                            name.find_first_not_of("0123456789", 37) == std::string::npos && name.size() > 37;
      if (!leftover && !hex32(name)) continue;
      struct stat st {};
      if (lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
      out.push_back({st.st_mtim, static_cast<std::uint64_t>(st.st_size), it->path(), leftover});
    }
  }
  return out;
}

}  // namespace

CacheTally verify_area_tally(const std::string& verify_dir) {
  CacheTally t;
  for (const Entry& e : entries_below(verify_dir)) t.add({1, e.bytes});
  return t;
}

CacheTally prune_verify_area(const std::string& verify_dir, std::uint64_t target, CacheTally* removed) {
  std::vector<Entry> entries = entries_below(verify_dir);
  CacheTally left, gone;
  std::vector<Entry> kept;
  for (Entry& e : entries) {
    if (e.leftover && abandoned_leftover(e.path)) {
      gone.add(remove_cache_entry(e.path));
    } else {
      left.add({1, e.bytes});
      kept.push_back(std::move(e));
    }
  }
  // Oldest use first; the path breaks ties, so that the order is the same on every run.
  std::sort(kept.begin(), kept.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.used.tv_sec, a.used.tv_nsec, a.path) < std::tie(b.used.tv_sec, b.used.tv_nsec, b.path);
  });
  for (const Entry& e : kept) {
    if (left.bytes <= target) break;
    if (e.leftover) continue;  // a write in progress: its run renames it into place
    const CacheTally freed = remove_cache_entry(e.path);
    gone.add(freed);
    left.entries -= 1;
    left.bytes -= e.bytes;  // gone, whether this run or another removed it
  }
  if (removed != nullptr) *removed = gone;
  return left;
}

void touch_verify_entry(const std::string& path) {
  utimensat(AT_FDCWD, path.c_str(), nullptr, 0);  // best effort: an old mtime only ages an entry
}

void VerifyCap::added(std::uint64_t bytes) {
  std::lock_guard<std::mutex> lock(m_mutex);
  if (!m_bytes) {
    m_bytes = verify_area_tally(m_dir).bytes;  // the entry just written included
  } else {
    *m_bytes += bytes;
  }
  if (*m_bytes > m_cap) m_bytes = prune_verify_area(m_dir, m_cap - m_cap / 10).bytes;
}

}  // namespace gc2cl
