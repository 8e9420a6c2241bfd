#include "pipeline/build_check.h"

#include <cstdio>
#include <algorithm>
#include <filesystem>

#include "pipeline/opencl_devices.h"
#include "pipeline/opencl_library.h"

#ifndef GC2CL_SOURCE_ROOT
#define GC2CL_SOURCE_ROOT "."
#endif

namespace gc2cl {

namespace fs = std::filesystem;

// The device the check builds on, and the context it builds in.
struct ClDeviceCompiler::Api {
  const OpenClLibrary* cl = nullptr;
  cl_device_id device = nullptr;
  cl_context context = nullptr;
};

ClDeviceCompiler::ClDeviceCompiler(const std::string& selector) : m_api(std::make_unique<Api>()) {
  Api& a = *m_api;
  const ClInventory inventory = list_cl_devices();
  if (!inventory.loaded || inventory.platforms.empty()) {
    m_why = inventory.why;
    m_no_match = !selector.empty();
    return;
  }
  const ClChoice choice = choose_cl_device(inventory, selector);
  if (choice.device == nullptr) {
    if (selector.empty()) {
      m_why = inventory.why;
    } else {
      m_no_match = true;
      m_why = "--device '" + selector + "' matches no OpenCL platform or device name; the devices here:\n" +
              describe_cl_devices(inventory);
      while (!m_why.empty() && m_why.back() == '\n') m_why.pop_back();
    }
    return;
  }
  a.cl = opencl_library(nullptr);
  a.device = static_cast<cl_device_id>(choice.device->id);
  m_device_name = choice.device->name;
  m_identity = choice.platform->name + "\n" + choice.platform->version + "\n" + m_device_name + "\n" +
               choice.device->version + "\n" + choice.device->driver_version + "\n";
  cl_int err = CL_SUCCESS;
  a.context = a.cl->create_context(nullptr, 1, &a.device, nullptr, nullptr, &err);
  if (err != CL_SUCCESS || a.context == nullptr) {
    m_why = "cannot create an OpenCL context (error " + std::to_string(err) + ")";
    a.context = nullptr;
    return;
  }
  m_ready = true;
}

ClDeviceCompiler::~ClDeviceCompiler() {
  if (m_api->context != nullptr) m_api->cl->release_context(m_api->context);
  // libOpenCL stays loaded: ICDs may register exit handlers.
}

bool ClDeviceCompiler::build(const std::string& text, const std::string& options,
                             std::string* log) const {
  const Api& a = *m_api;
  log->clear();
  if (!m_ready) return false;
  const char* src = text.c_str();
  const std::size_t len = text.size();
  cl_int err = CL_SUCCESS;
  cl_program prog = a.cl->create_program(a.context, 1, &src, &len, &err);
  if (err != CL_SUCCESS || prog == nullptr) {
    *log = "clCreateProgramWithSource failed (error " + std::to_string(err) + ")";
    return false;
  }
  // Some ICDs (PoCL) also print the compiler's summary ("3 warnings generated.") on stderr: the
  // log below is what counts; the build worker's stderr is dropped (cl_worker_pool.h).
  err = a.cl->build_program(prog, 1, &a.device, options.c_str(), nullptr, nullptr);
  std::size_t size = 0;
  a.cl->build_info(prog, a.device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &size);
  std::string text_log(size, '\0');
  if (size > 0) a.cl->build_info(prog, a.device, CL_PROGRAM_BUILD_LOG, size, text_log.data(), nullptr);
  while (!text_log.empty() && (text_log.back() == '\0' || text_log.back() == '\n')) text_log.pop_back();
  a.cl->release_program(prog);
  if (err != CL_SUCCESS && text_log.empty()) {
    text_log = "clBuildProgram failed (error " + std::to_string(err) + ")";
  }
  *log = std::move(text_log);
  return err == CL_SUCCESS;
}

std::string normalize_build_log(const std::string& log, const std::string& cl_name) {
  static const char* const k_kinds[] = {"fatal error", "error", "warning", "note"};
  std::string out;
  std::size_t pos = 0;
  while (pos < log.size()) {
    std::size_t nl = log.find('\n', pos);
    if (nl == std::string::npos) nl = log.size();
    std::string line = log.substr(pos, nl - pos);
    pos = nl + 1;
    for (const char* kind : k_kinds) {
      const std::string lead = std::string(kind) + ": ";
      if (line.compare(0, lead.size(), lead) != 0) continue;
      // "error: PATH:L:C: MESSAGE" (PoCL) -> "PATH:L:C: error: MESSAGE"
      const std::size_t cl = line.find(".cl:", lead.size());
      if (cl == std::string::npos) break;
      std::size_t p = cl + 4, numbers = 0;
      while (p < line.size() && numbers < 2) {
        const std::size_t colon = line.find(':', p);
        if (colon == std::string::npos || colon == p ||
            line.substr(p, colon - p).find_first_not_of("0123456789") != std::string::npos) {
          break;
        }
        ++numbers;
        p = colon + 1;
      }
      if (numbers == 0) break;
      std::string message = line.substr(p);
      if (!message.empty() && message[0] == ' ') message.erase(0, 1);
      line = cl_name + line.substr(cl + 3, p - cl - 3) + " " + kind + ": " + message;
      break;
    }
    // "TMP/x.cl:L:C: error: ..." -> "NAME:L:C: error: ..."
    const std::size_t cl = line.find(".cl:");
    const std::size_t space = line.find(' ');
    if (cl != std::string::npos && (space == std::string::npos || cl < space) &&
        line.compare(0, cl_name.size() + 1, cl_name + ":") != 0) {
      line = cl_name + line.substr(cl + 3);
    }
    out += line;
    if (nl < log.size()) out += '\n';
  }
  return out;
}

std::vector<CompilerMessage> parse_compiler_messages(const std::string& output) {
  std::vector<CompilerMessage> out;
  std::size_t pos = 0;
  while (pos < output.size()) {
    std::size_t nl = output.find('\n', pos);
    if (nl == std::string::npos) nl = output.size();
    const std::string line = output.substr(pos, nl - pos);
    pos = nl + 1;
    // FILE:LINE:COL: SEVERITY: MESSAGE, FILE may hold ':' only before the last two numbers.
    // GCC reports its own crash as "internal compiler error".
    static const char* const k_kinds[] = {"internal compiler error", "fatal error", "error",
                                          "warning", "note"};
    for (const char* kind : k_kinds) {
      const std::string marker = std::string(": ") + kind + ": ";
      const std::size_t m = line.find(marker);
      if (m == std::string::npos) continue;
      const std::string head = line.substr(0, m);  // FILE:LINE:COL or FILE:LINE
      std::size_t c2 = head.rfind(':');
      if (c2 == std::string::npos) break;
      std::size_t c1 = head.rfind(':', c2 - 1);
      auto digits = [](const std::string& s) {
        return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
      };
      CompilerMessage msg;
      if (c1 != std::string::npos && digits(head.substr(c1 + 1, c2 - c1 - 1)) &&
          digits(head.substr(c2 + 1))) {
        msg.file = head.substr(0, c1);
        msg.line = std::stoi(head.substr(c1 + 1, c2 - c1 - 1));
        msg.col = std::stoi(head.substr(c2 + 1));
      } else if (digits(head.substr(c2 + 1))) {
        msg.file = head.substr(0, c2);
        msg.line = std::stoi(head.substr(c2 + 1));
      } else {
        break;
      }
      msg.severity = kind;
      msg.message = line.substr(m + marker.size());
      out.push_back(std::move(msg));
      break;
    }
  }
  return out;
}

LineMap::LineMap(const Document& doc) : m_source(doc.original().path()), m_doc(doc) {
  const std::string& t = doc.text();
  m_line_starts.push_back(0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '\n') m_line_starts.push_back(i + 1);
  }
}

bool LineMap::map(int line, int col, int* source_line, int* source_col) const {
  if (line < 1 || static_cast<std::size_t>(line) > m_line_starts.size()) return false;
  const std::size_t begin = m_line_starts[static_cast<std::size_t>(line) - 1];
  const std::size_t end = static_cast<std::size_t>(line) < m_line_starts.size()
                              ? m_line_starts[static_cast<std::size_t>(line)]
                              : m_doc.text().size();
  std::size_t src = 0;
  const std::size_t at = begin + static_cast<std::size_t>(col > 0 ? col - 1 : 0);
  bool found = at < end && m_doc.source_offset(at, &src);
  for (std::size_t o = begin; !found && o < end; ++o) found = m_doc.source_offset(o, &src);
  if (!found) return false;
  const LineCol lc = m_doc.original().line_col(src);
  *source_line = lc.line;
  *source_col = lc.col;
  return true;
}

std::vector<std::string> export_header_dirs(const std::string& export_dir) {
  std::vector<std::string> dirs = {"."};
  std::error_code ec;
  std::vector<std::string> found;
  for (auto it = fs::recursive_directory_iterator(export_dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string ext = it->path().extension().string();
    if (ext != ".h" && ext != ".hpp" && ext != ".cuh") continue;
    const std::string rel = fs::relative(it->path().parent_path(), export_dir, ec).generic_string();
    if (!rel.empty() && rel != ".") found.push_back(rel);
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  dirs.insert(dirs.end(), found.begin(), found.end());
  return dirs;
}

std::string helper_runtime_dir(const std::string& which) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path prefix = exe.parent_path() / "..";
    const fs::path installed = which == "device" ? prefix / "share" / "gc2cl" / "device"
                                                 : prefix / "include" / "gc2cl";
    if (fs::exists(installed / (which == "device" ? "gc2cl_device.h" : "opencl_helper.h"), ec)) {
      return installed.lexically_normal().string();
    }
  }
  return std::string(GC2CL_SOURCE_ROOT) + "/helper_runtime/" + which;
}

}  // namespace gc2cl
