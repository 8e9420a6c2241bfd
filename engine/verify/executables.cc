#include "verify/executables.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "file_bytes.h"
#include "pipeline/run_process.h"

#ifndef GC2CL_RUNTIME_LIBRARIES
#define GC2CL_RUNTIME_LIBRARIES ""
#endif
#ifndef GC2CL_LIBRARY_EMULATIONS
#define GC2CL_LIBRARY_EMULATIONS ""
#endif
#ifndef GC2CL_RUNTIME_LINK_FLAGS
#define GC2CL_RUNTIME_LINK_FLAGS ""
#endif

namespace fs = std::filesystem;

namespace gc2cl {

namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string compiler() {
  const char* cxx = std::getenv("CXX");
  return cxx != nullptr && *cxx != '\0' ? cxx : "c++";
}

std::string tail(const std::string& text, std::size_t max = 4000) {
  return text.size() <= max ? text : "..." + text.substr(text.size() - max);
}

int shell(const std::string& command, const std::string& log_path, std::string* log) {
  const int status = std::system((command + " > " + quote(log_path) + " 2>&1").c_str());
  read_file(log_path, log);
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// A compile or link under the build time limit (GC2CL_BUILD_TIMEOUT): hostile source (one
// expression of 200,000 terms) kept GCC busy for minutes, until the memory ran out.
int limited_shell(const std::string& command, const std::string& log_path, std::string* log) {
  const long limit = std::max(1L, std::lround(build_timeout_seconds()));
  const int status = shell("timeout -k 5 " + std::to_string(limit) + " " + command, log_path, log);
  if (status == 124) {  // timeout's own status (137 may be the memory running out)
    *log = "the C++ compiler timed out after " + std::to_string(limit) +
           " s (GC2CL_BUILD_TIMEOUT)\n" + tail(*log, 1000);
  }
  return status;
}

// The reference is compiled without contraction or fast math, so its floating point is the C++
// abstract machine's; the harness and the export's headers see CUDA through cuda_reference.h.
std::string flags(Flavor flavor, const std::vector<std::string>& include_dirs, bool sanitize) {
  std::string f = " -std=c++17 -O1 -w -ffp-contract=off -fno-fast-math";
  if (sanitize) f += " -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer";
  // -frounding-math: the reference's directed-rounding runs (accuracy mode) round every
  // operation as asked, none folded at compile time in round-to-nearest.
  if (flavor == Flavor::Reference) f += " -frounding-math -include cuda_reference.h";
  for (const std::string& d : include_dirs) f += " -I " + quote(d);
  return f;
}

}  // namespace

BuildResult compile_objects(Flavor flavor, const std::string& src_dir,
                            const std::vector<std::string>& sources, const std::string& obj_dir,
                            const std::vector<std::string>& include_dirs, bool sanitize) {
  BuildResult r;
  std::error_code ec;
  fs::create_directories(obj_dir, ec);
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const std::string& s = sources[i];
    const bool c = s.size() > 2 && s.compare(s.size() - 2, 2, ".c") == 0;
    const std::string obj = (fs::path(obj_dir) / (std::to_string(i) + ".o")).string();
    const std::string cmd = compiler() + (c ? " -x c++" : "") + flags(flavor, include_dirs, sanitize) + " -c " +
                            quote((fs::path(src_dir) / s).string()) + " -o " + quote(obj);
    if (limited_shell(cmd, obj + ".log", &r.log) != 0) {
      r.log = s + ":\n" + tail(r.log);
      return r;
    }
  }
  r.ok = true;
  return r;
}

BuildResult link_executable(Flavor flavor, const std::string& harness, const std::string& obj_dir,
                            const std::vector<std::string>& include_dirs, const std::string& exe,
                            const std::vector<std::string>& extra_libs, bool sanitize) {
  BuildResult r;
  std::string cmd = compiler() + flags(flavor, include_dirs, sanitize) + " " + quote(harness);
  std::error_code ec;
  std::vector<std::string> objects;
  for (const auto& e : fs::directory_iterator(obj_dir, ec)) {
    if (e.path().extension() == ".o") objects.push_back(e.path().string());
  }
  std::sort(objects.begin(), objects.end());
  for (const std::string& o : objects) cmd += " " + quote(o);
  for (const std::string& l : extra_libs) cmd += " " + l;
  cmd += " -lm -o " + quote(exe);
  r.ok = limited_shell(cmd, exe + ".log", &r.log) == 0;
  if (!r.ok) r.log = tail(r.log);
  return r;
}

std::vector<std::string> sanitizer_environment() {
  const std::string code = std::to_string(k_sanitizer_exit);
  return {"ASAN_OPTIONS=detect_leaks=0:exitcode=" + code + ":abort_on_error=0",
          "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=" + code};
}

std::string sanitizer_summary(const std::string& log) {
  const std::size_t at = log.rfind("SUMMARY: ");
  if (at != std::string::npos) return log.substr(at + 9, log.find('\n', at) - at - 9);
  const std::size_t ub = log.find("runtime error: ");
  if (ub == std::string::npos) return "";
  const std::size_t start = log.rfind('\n', ub);
  const std::size_t from = start == std::string::npos ? 0 : start + 1;
  return log.substr(from, log.find('\n', ub) - from);
}

RunResult run_executable(const std::string& exe, const std::string& in, const std::string& out,
                         const std::vector<std::string>& env, int timeout_s) {
  std::string cmd = "env";
  for (const std::string& e : env) cmd += " " + quote(e);
  cmd += " timeout " + std::to_string(timeout_s) + " " + quote(exe) + " " + quote(in) + " " + quote(out);
  RunResult r;
  r.exit_code = shell(cmd, out + ".log", &r.log);
  r.log = tail(r.log, 2000);
  return r;
}

namespace {
std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find(separator, pos);
    if (end == std::string::npos) end = text.size();
    if (end > pos) parts.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return parts;
}
}  // namespace

std::vector<std::string> translated_libraries(const std::string& out_dir,
                                              const std::vector<std::string>& sources) {
  std::vector<std::string> libs;
  std::string text;
  for (const std::string& s : sources) {
    std::string t;
    if (read_file((fs::path(out_dir) / s).string(), &t)) text += t;
  }
  // Library emulations only where the code calls them (as the out-dir's CMakeLists does), each
  // followed by the system library it runs on: "archive,-lsystem|...|bridge", from CMake.
  for (const std::string& group : split(GC2CL_LIBRARY_EMULATIONS, '|')) {
    const bool needed = group.find("gc2cl_blas") != std::string::npos     ? text.find("cublas") != std::string::npos
                        : group.find("gc2cl_solver") != std::string::npos ? text.find("cusolver") != std::string::npos
                        : group.find("gc2cl_fft") != std::string::npos    ? text.find("cufft") != std::string::npos
                        : group.find("gc2cl_thrust") != std::string::npos ? text.find("mwCallThrust") != std::string::npos ||
                                                                                text.find("SortImplWithIndex") != std::string::npos
                                                                          : true;  // the bridge
    if (!needed) continue;
    for (const std::string& part : split(group, ',')) libs.push_back(quote(part));
  }
  for (const std::string& lib : split(GC2CL_RUNTIME_LIBRARIES, '|')) libs.push_back(quote(lib));
  libs.push_back("-lOpenCL -lpthread -ldl");
  if (*GC2CL_RUNTIME_LINK_FLAGS != '\0') libs.push_back(GC2CL_RUNTIME_LINK_FLAGS);
  return libs;
}

}  // namespace gc2cl
