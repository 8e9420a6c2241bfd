// Building what `translate --check` emitted: every .cl on the OpenCL device (--device) and
// every .cpp with the system C++ compiler, with the compiler messages mapped back to the original
// .cu lines through the documents' provenance. libOpenCL is opened at run time (dlopen), so the
// engine has no link dependency on OpenCL and a machine without it just skips the device check.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "diagnostic.h"
#include "pipeline/run_process.h"
#include "rules/document.h"

namespace gc2cl {

// The device `selector` names (opencl_devices.h; "" = the first device of the first platform
// that has one).
class ClDeviceCompiler {
 public:
  explicit ClDeviceCompiler(const std::string& selector = "");
  ~ClDeviceCompiler();
  ClDeviceCompiler(const ClDeviceCompiler&) = delete;
  ClDeviceCompiler& operator=(const ClDeviceCompiler&) = delete;
  bool available() const { return m_ready; }
  const std::string& unavailable_reason() const { return m_why; }
  // A --device selector that no device matches (unavailable_reason() lists the devices).
  bool selector_unmatched() const { return m_no_match; }
  const std::string& device_name() const { return m_device_name; }
  // The platform's and device's names and versions (and the driver's), one per line.
  const std::string& identity() const { return m_identity; }
  // Builds `text` with `options`; false (with the build log) when the build fails. Safe to call
  // from several threads at once (OpenCL's calls are thread-safe; each build is its own program).
  bool build(const std::string& text, const std::string& options, std::string* log) const;

 private:
  struct Api;
  std::unique_ptr<Api> m_api;
  bool m_ready = false;
  bool m_no_match = false;
  std::string m_why;
  std::string m_device_name;
  std::string m_identity;
};

// One "FILE:LINE:COL: error|warning: MESSAGE" line of a compiler's output (clang, gcc, PoCL).
struct CompilerMessage {
  std::string file;
  int line = 0;
  int col = 0;
  std::string severity;  // "error", "warning", "fatal error", "note"
  std::string message;
};
std::vector<CompilerMessage> parse_compiler_messages(const std::string& output);

// An OpenCL build log made deterministic and parseable: the ICD's temporary file names become
// `cl_name`, PoCL's "error: FILE:L:C: MESSAGE" becomes "FILE:L:C: error: MESSAGE".
std::string normalize_build_log(const std::string& log, const std::string& cl_name);

// Output line -> original source position, made from a document before its text is handed on.
class LineMap {
 public:
  LineMap() = default;
  explicit LineMap(const Document& doc);
  // Maps an output line:col to the original file's line:col; false when the line is generated
  // text standing for no source bytes.
  bool map(int line, int col, int* source_line, int* source_col) const;
  const std::string& source_path() const { return m_source; }

 private:
  std::string m_source;
  std::vector<std::size_t> m_line_starts;  // output offsets
  Document m_doc;
};

// The folders of an export (relative, "." for the top) that hold headers, the top first: what
// its own build passes as include paths (an export split into src/ and include/ needs both).
std::vector<std::string> export_header_dirs(const std::string& export_dir);

// helper_runtime/<which> ("include" or "device") of the source tree, or of the install
// (../include/gc2cl, ../share/gc2cl/device beside the executable).
std::string helper_runtime_dir(const std::string& which);

}  // namespace gc2cl
