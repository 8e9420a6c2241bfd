#include "pipeline/device_identity.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <vector>

#include "file_bytes.h"

extern char** environ;

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

constexpr const char* k_kind = "device";

// Variables that choose or configure the OpenCL implementation (POCL_CACHE_DIR only says where
// PoCL keeps its binaries, not what a build does).
bool relevant_env(const std::string& entry) {
  for (const char* p : {"POCL_", "OCL_ICD", "OPENCL_", "LD_LIBRARY_PATH=", "LD_PRELOAD="}) {
    if (entry.compare(0, std::strlen(p), p) == 0) return entry.compare(0, 15, "POCL_CACHE_DIR=") != 0;
  }
  return false;
}

// The inputs that are cheap to read: environment, ICD files, the CPU PoCL compiles for.
std::string inputs() {
  std::string out = "gc2cl-device-inputs 1\n";
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    if (relevant_env(*e)) env.emplace_back(*e);
  }
  std::sort(env.begin(), env.end());
  for (const std::string& e : env) out += "env " + e + "\n";
  const char* vendors_env = std::getenv("OCL_ICD_VENDORS");
  const std::string vendors = vendors_env != nullptr ? vendors_env : "/etc/OpenCL/vendors";
  std::vector<std::string> icds;
  std::error_code ec;
  for (auto it = fs::directory_iterator(vendors, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    icds.push_back(it->path().string());
  }
  std::sort(icds.begin(), icds.end());
  for (const std::string& p : icds) {
    std::string bytes;
    read_file(p, &bytes);
    out += "icd " + p + " " + std::to_string(bytes.size()) + "\n" + bytes + "\n";
  }
  std::string cpuinfo;
  read_file("/proc/cpuinfo", &cpuinfo);
  std::istringstream lines(cpuinfo);
  std::string line;
  bool model = false, flags = false;
  while (std::getline(lines, line) && !(model && flags)) {
    if (!model && line.compare(0, 10, "model name") == 0) model = true, out += line + "\n";
    if (!flags && line.compare(0, 5, "flags") == 0) flags = true, out += line + "\n";
  }
  return out;
}

// "PATH\tSIZE\tMTIME_NS\tINODE\tDEVICE"; "" when PATH is not a regular file.
std::string stat_line(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return "";
  return path + "\t" + std::to_string(st.st_size) + "\t" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec) + "\t" + std::to_string(st.st_ino) + "\t" +
         std::to_string(st.st_dev);
}

// Every file mapped into this process now (its executable and shared objects), with its stat.
std::string mapped_objects() {
  std::string maps;
  read_file("/proc/self/maps", &maps);
  std::set<std::string> paths;
  std::istringstream lines(maps);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    if (path.find(" (deleted)") != std::string::npos) continue;
    paths.insert(path);
  }
  std::string out;
  for (const std::string& p : paths) {
    const std::string s = stat_line(p);
    if (!s.empty()) out += "object " + s + "\n";
  }
  return out;
}

}  // namespace

std::string recorded_device_identity(const VerifyCache& cache, const std::string& selector) {
  const std::string key = inputs() + (selector.empty() ? "" : "selector " + selector + "\n");
  const std::optional<std::string> value = cache.lookup(k_kind, key);
  if (!value) return "";
  std::istringstream lines(*value);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.compare(0, 7, "object ") != 0) continue;
    const std::string path = line.substr(7, line.find('\t') - 7);
    if (stat_line(path) != line.substr(7)) return "";  // updated, moved or gone
  }
  return key + *value;
}

std::string record_device_identity(const VerifyCache& cache, const std::string& names,
                                   const std::string& selector) {
  const std::string key = inputs() + (selector.empty() ? "" : "selector " + selector + "\n");
  const std::string value = mapped_objects() + "names " + names + "\n";
  cache.store(k_kind, key, value);
  return key + value;
}

}  // namespace gc2cl
