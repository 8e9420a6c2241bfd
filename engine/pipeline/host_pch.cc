#include "pipeline/host_pch.h"

#include <unistd.h>

#include <cstdint>
#include <filesystem>

#include "file_bytes.h"
#include "pipeline/build_check.h"
#include "pipeline/cache_dir.h"
#include "pipeline/cache_entries.h"

namespace gc2cl {

namespace fs = std::filesystem;

HelperPch::HelperPch(std::string cxx, std::string cxx_version, std::string helper_include,
                     std::vector<std::string> flags)
    : m_cxx(std::move(cxx)),
      m_version(std::move(cxx_version)),
      m_include(std::move(helper_include)),
      m_flags(std::move(flags)) {}

HelperPch::~HelperPch() {
  if (m_preparer.joinable()) m_preparer.join();
}

void HelperPch::prepare_async(bool make) {
  m_make = make;
  m_preparer = std::thread([this] { dir(); });
}

const std::string& HelperPch::dir() {
  std::call_once(m_once, [this] { m_dir = make(); });
  return m_dir;
}

std::string HelperPch::make() const {
  // clang looks for a PCH only with -include-pch; its --version says so.
  if (m_version.find("Free Software Foundation") == std::string::npos ||
      m_version.find("clang") != std::string::npos) {
    return "";
  }
  const std::string cache = gc2cl_cache_dir();
  const std::string header = m_include + "/opencl_helper.h";
  std::string bytes;
  if (cache.empty() || !read_file(header, &bytes)) return "";
  std::uint64_t key = k_fnv_offset;
  key = fnv1a(key, m_cxx);
  key = fnv1a(key, m_version);
  for (const std::string& f : m_flags) key = fnv1a(key, f);
  key = fnv1a(key, bytes);
  // Named by the helper header's owner too, so that another version's PCH is pruned by name.
  const std::uint64_t owner = pch_owner(bytes);
  const fs::path dir = cache_entry_path(CacheKind::Pch, owner, key);
  const std::string name = dir.filename().string();
  std::error_code ec;
  if (fs::is_regular_file(dir / "opencl_helper.h.gch", ec)) return dir.string();
  if (!m_make) return "";
  // Made in a folder of this process's own, then renamed into place: a run beside this one
  // never sees half a file.
  const fs::path tmp = fs::path(cache) / (name + ".tmp-" + std::to_string(getpid()));
  fs::create_directories(tmp, ec);
  if (ec) return "";
  std::vector<std::string> argv = {m_cxx};
  argv.insert(argv.end(), m_flags.begin(), m_flags.end());
  argv.insert(argv.end(), {"-x", "c++-header", header, "-o", (tmp / "opencl_helper.h.gch").string()});
  const ProcessResult p = run_process(argv);
  if (!p.ran || p.status != 0) {
    fs::remove_all(tmp, ec);
    return "";
  }
  fs::rename(tmp, dir, ec);
  if (ec) {  // another run put it there first
    fs::remove_all(tmp, ec);
    if (!fs::is_regular_file(dir / "opencl_helper.h.gch", ec)) return "";
    return dir.string();
  }
  wrote_new_cache_entry(CacheKind::Pch, owner);
  return dir.string();
}

}  // namespace gc2cl
