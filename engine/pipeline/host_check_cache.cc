#include "pipeline/host_check_cache.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "file_bytes.h"
#include "pipeline/translate.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

constexpr const char* k_kind = "cpp";
constexpr const char* k_out = "<OUT>";

void replace_all(std::string* s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (std::size_t p = s->find(from); p != std::string::npos; p = s->find(from, p + to.size())) {
    s->replace(p, from.size(), to);
  }
}

std::string absolute_normal(const std::string& p) {
  std::error_code ec;
  return fs::absolute(p, ec).lexically_normal().string();
}

bool exists(const std::string& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0;
}

// OUT's files, relative and sorted: a new file there can change what an #include finds.
std::string listing(const std::string& out_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(out_dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    names.push_back(fs::relative(it->path(), out_dir, ec).generic_string());
  }
  std::sort(names.begin(), names.end());
  std::string out;
  for (const std::string& n : names) out += n + "\n";
  return out;
}

// The compiler's own #include <...> folders, from `CXX FLAGS -E -v -x c++ /dev/null`.
std::vector<std::string> system_dirs(const std::vector<std::string>& argv) {
  std::vector<std::string> probe = {argv[0]};
  for (const std::string& a : argv) {
    if (a.compare(0, 5, "-std=") == 0) probe.push_back(a);
  }
  probe.insert(probe.end(), {"-E", "-v", "-x", "c++", "/dev/null", "-o", "/dev/null"});
  const ProcessResult r = run_process(probe);
  std::vector<std::string> dirs;
  std::istringstream lines(r.output);
  std::string line;
  bool in_list = false;
  while (std::getline(lines, line)) {
    if (line.find("search starts here:") != std::string::npos) in_list = true;
    else if (line == "End of search list.") break;
    else if (in_list && !line.empty() && line[0] == ' ') dirs.push_back(absolute_normal(line.substr(1)));
  }
  return dirs;
}

std::string temp_depfile() {
  static std::atomic<int> counter{0};
  std::error_code ec;
  return (fs::temp_directory_path(ec) / ("gc2cl-deps-" + std::to_string(getpid()) + "-" +
                                         std::to_string(counter++) + ".d"))
      .string();
}

struct Manifest {
  std::string text;  // "dep\tPATH\tDIGEST" and "absent\tPATH" lines
  bool ok = true;
};

// The manifest of a compile from its dependency list: digests of the files read, and every
// place in the search folders before the one a header was found in (or anywhere, for a header
// found nowhere) that must stay empty.
Manifest manifest_of(const std::vector<std::string>& deps, const std::vector<std::string>& search,
                     const std::string& cpp_dir, const std::string& abs_out) {
  Manifest m;
  auto rel_out = [&](const std::string& p) {
    return p.compare(0, abs_out.size() + 1, abs_out + "/") == 0 ? k_out + p.substr(abs_out.size()) : p;
  };
  for (const std::string& d : deps) {
    const std::string p = absolute_normal(d);
    if (!exists(p)) {  // -MG: a header found nowhere, named as written
      for (const std::string& dir : search) {
        const std::string place = absolute_normal(dir + "/" + d);
        if (exists(place)) continue;
        m.text += "absent\t" + rel_out(place) + "\n";
      }
      m.text += "absent\t" + rel_out(absolute_normal(cpp_dir + "/" + d)) + "\n";
      continue;
    }
    std::string bytes;
    if (!read_file(p, &bytes)) {
      m.ok = false;
      return m;
    }
    m.text += "dep\t" + rel_out(p) + "\t" + digest128(bytes) + "\n";
    for (std::size_t i = 0; i < search.size(); ++i) {
      const std::string& dir = search[i];
      if (p.compare(0, dir.size() + 1, dir + "/") != 0) continue;
      const std::string rest = p.substr(dir.size() + 1);
      for (std::size_t j = 0; j < i; ++j) {
        const std::string place = absolute_normal(search[j] + "/" + rest);
        if (!exists(place)) m.text += "absent\t" + rel_out(place) + "\n";
      }
      break;
    }
  }
  return m;
}

}  // namespace

// A header's digest and a place's existence, looked up once per run: the TUs of an export read
// mostly the same few hundred headers.
std::string HostCheckCache::digest_of(const std::string& path) const {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto it = m_digests.find(path);
    if (it != m_digests.end()) return it->second;
  }
  std::string bytes;
  const std::string d = read_file(path, &bytes) ? digest128(bytes) : "";
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_digests.emplace(path, d).first->second;
}

bool HostCheckCache::exists_now(const std::string& path) const {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    const auto it = m_exists.find(path);
    if (it != m_exists.end()) return it->second;
  }
  const bool e = exists(path);
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_exists.emplace(path, e).first->second;
}

// True while every line of the manifest still holds.
bool HostCheckCache::manifest_holds(const std::string& text, const std::string& abs_out) const {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos) return false;
    const std::string what = line.substr(0, tab);
    const std::size_t tab2 = line.find('\t', tab + 1);
    std::string path = line.substr(tab + 1, tab2 == std::string::npos ? std::string::npos : tab2 - tab - 1);
    if (path.compare(0, std::string(k_out).size(), k_out) == 0) path = abs_out + path.substr(5);
    if (what == "absent") {
      if (exists_now(path)) return false;
    } else if (what == "dep" && tab2 != std::string::npos) {
      const std::string d = digest_of(path);
      if (d.empty() || d != line.substr(tab2 + 1)) return false;
    } else {
      return false;
    }
  }
  return true;
}


std::vector<std::string> parse_depfile(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  bool target_done = false;
  auto end_token = [&] {
    if (cur.empty()) return;
    if (target_done) out.push_back(cur);
    else if (cur.back() == ':') target_done = true;
    cur.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    if (c == '\\' && (next == '\n' || next == '\r')) {  // a continued line
      end_token();
      ++i;
    } else if (c == '\\' && next == ' ') {  // an escaped space in a path
      cur += ' ';
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      end_token();
    } else {
      cur += c;
    }
  }
  end_token();
  return out;
}

namespace {

// "compiler CXX -> RESOLVED\nSIZE MTIME INODE\n"; without the second line when it is not found.
std::string resolved_compiler(const std::string& cxx) {
  std::string path = cxx;
  if (cxx.find('/') == std::string::npos) {
    const char* env_path = std::getenv("PATH");
    std::istringstream dirs(env_path != nullptr ? env_path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      if (!dir.empty() && access((dir + "/" + cxx).c_str(), X_OK) == 0) {
        path = dir + "/" + cxx;
        break;
      }
    }
  }
  std::error_code ec;
  const std::string real = fs::canonical(path, ec).string();
  struct stat st {};
  std::string id = "compiler " + cxx + " -> " + real + "\n";
  if (!ec && stat(real.c_str(), &st) == 0) {
    id += std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
          std::to_string(st.st_mtim.tv_nsec) + " " + std::to_string(st.st_ino) + "\n";
  }
  return id;
}

}  // namespace

std::string host_compiler_identity(const std::string& cxx, const std::string& version_output) {
  return resolved_compiler(cxx) + version_output;
}

ProcessResult compiler_version(const VerifyCache& cache, const std::string& cxx) {
  const std::string key = "gc2cl-cxx-version 1\n" + resolved_compiler(cxx);
  const bool found = std::count(key.begin(), key.end(), '\n') == 3;
  if (found) {
    if (std::optional<std::string> v = cache.lookup("cxx", key)) {
      ProcessResult r;
      r.ran = true;
      r.status = 0;
      r.output = std::move(*v);
      return r;
    }
  }
  ProcessResult r = run_process({cxx, "--version"});
  if (found && r.ran && r.status == 0) cache.store("cxx", key, r.output);
  return r;
}

HostCheckCache::HostCheckCache(const VerifyCache& cache, std::string compiler)
    : m_cache(cache), m_compiler(std::move(compiler)) {}

HostCheckResult HostCheckCache::check(const std::vector<std::string>& argv,
                                      const std::function<std::vector<std::string>()>& extra,
                                      const std::string& out_dir, const std::string& cpp) const {
  HostCheckResult r;
  const std::string abs_out = absolute_normal(out_dir);
  auto with_extra = [&] {
    std::vector<std::string> run = argv, more = extra();
    run.insert(run.begin() + 1, more.begin(), more.end());
    return run;
  };
  if (!m_cache.enabled()) {
    r.process = run_process(with_extra());
    return r;
  }
  std::string key = "gc2cl-verify-cpp 1\n" + gc2cl_version() + "\n" + m_compiler + "\n";
  // Variables GCC reads that change where headers are found or which compiler parts run.
  for (const char* v : {"CPATH", "CPLUS_INCLUDE_PATH", "C_INCLUDE_PATH", "GCC_EXEC_PREFIX",
                        "COMPILER_PATH", "GCC_COMPARE_DEBUG"}) {
    if (const char* value = std::getenv(v)) key += std::string(v) + "=" + value + "\n";
  }
  key += "argv\n";
  for (std::string a : argv) {
    replace_all(&a, out_dir, k_out);
    key += a + "\n";
  }
  std::string cpp_bytes;
  read_file(cpp, &cpp_bytes);
  key += "files in OUT\n" + listing(out_dir) + "cpp\n" + cpp_bytes;
  if (const std::optional<std::string> value = m_cache.lookup(k_kind, key)) {
    const std::size_t end = value->find("\nstatus\t");
    if (end != std::string::npos && manifest_holds(value->substr(0, end + 1), abs_out)) {
      const std::size_t nl = value->find('\n', end + 8);
      if (nl != std::string::npos) {
        r.cached = true;
        r.process.ran = true;
        r.process.status = std::atoi(value->substr(end + 8, nl - end - 8).c_str());
        r.process.output = value->substr(nl + 1);
        replace_all(&r.process.output, k_out, out_dir);
        return r;
      }
    }
  }
  // A miss: compile, listing the files read; when the compile stops early, list them again
  // with missing headers kept (-M -MG), since GCC writes no list for a failed compile.
  const std::string depfile = temp_depfile();
  const std::vector<std::string> run = with_extra();
  std::vector<std::string> with_deps = run;
  with_deps.insert(with_deps.end(), {"-MD", "-MF", depfile});
  r.process = run_process(with_deps);
  if (!r.process.ran || r.process.signal != 0 || r.process.timed_out) return r;  // not cached
  std::string deps;
  if (!read_file(depfile, &deps)) {
    std::vector<std::string> list = run;
    std::replace(list.begin(), list.end(), std::string("-fsyntax-only"), std::string("-M"));
    list.insert(list.end(), {"-MG", "-MF", depfile});
    run_process(list);
    if (!read_file(depfile, &deps)) return r;
  }
  std::error_code ec;
  fs::remove(depfile, ec);
  std::vector<std::string> search;
  for (std::size_t i = 0; i + 1 < argv.size(); ++i) {
    if (argv[i] == "-I") search.push_back(absolute_normal(argv[i + 1]));
  }
  static std::once_flag once;
  static std::vector<std::string> system;
  std::call_once(once, [&] { system = system_dirs(argv); });
  search.insert(search.end(), system.begin(), system.end());
  const Manifest m = manifest_of(parse_depfile(deps), search, fs::path(cpp).parent_path().string(), abs_out);
  if (!m.ok) return r;
  std::string output = r.process.output;
  replace_all(&output, out_dir, k_out);
  m_cache.store(k_kind, key, m.text + "status\t" + std::to_string(r.process.status) + "\n" + output);
  return r;
}

}  // namespace gc2cl
