#include "pipeline/verify_outputs.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "pipeline/sdk_headers.h"
#include "pipeline/translate_unit.h"
#include "rules/error_codes.h"
#include "translate/build_isolation.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

std::string first_line_of(const std::string& text) {
  const std::size_t nl = text.find('\n');
  return nl == std::string::npos ? text : text.substr(0, nl);
}

bool is_error_message(const CompilerMessage& m) {
  return m.severity == "error" || m.severity == "fatal error" ||
         m.severity == "internal compiler error";
}

// A compiler message in an emitted file, charged to the original source line through `map`
// (or left at the emitted file and line when that line is generated text).
Diagnostic build_diag(const char* code, const CompilerMessage& m, const std::string& emitted,
                      const LineMap& map, const std::string& what) {
  Diagnostic d;
  d.code = code;
  d.severity = Severity::Error;
  int line = 0, col = 0;
  if (map.map(m.line, m.col, &line, &col)) {
    d.file = map.source_path();
    d.line = line;
    d.col = col;
    d.message = what + " " + emitted + ":" + std::to_string(m.line) + ": " + m.message;
  } else {
    d.file = emitted;
    d.line = m.line;
    d.col = m.col;
    d.message = what + ": " + m.message;
  }
  return d;
}

long long elapsed_ns(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - since)
      .count();
}

}  // namespace

BuildCheck VerificationClock::timed(const BuildCheck& check) {
  BuildCheck t = check;
  if (check.build_cl) {
    t.build_cl = [this, inner = check.build_cl](const std::string& text, const std::string& cl_rel,
                                                std::string* log) {
      const auto start = std::chrono::steady_clock::now();
      const bool ok = inner(text, cl_rel, log);
      m_cl_ns += elapsed_ns(start);
      ++m_cl_builds;
      return ok;
    };
  }
  if (check.compile_cpp) {
    t.compile_cpp = [this, inner = check.compile_cpp](const std::string& cpp_rel, std::string* output) {
      const auto start = std::chrono::steady_clock::now();
      const bool ok = inner(cpp_rel, output);
      m_cpp_ns += elapsed_ns(start);
      ++m_cpp_compiles;
      return ok;
    };
  }
  return t;
}

VerificationTime VerificationClock::total() const {
  VerificationTime t;
  t.cl_builds = m_cl_builds;
  t.cl_seconds = static_cast<double>(m_cl_ns.load()) * 1e-9;
  t.cpp_compiles = m_cpp_compiles;
  t.cpp_seconds = static_cast<double>(m_cpp_ns.load()) * 1e-9;
  return t;
}

std::string verification_line(const VerificationTime& time, int jobs) {
  if (time.cl_builds == 0 && time.cpp_compiles == 0) return "";
  char buf[200];
  std::snprintf(buf, sizeof buf, "gc2cl: verification took: %d OpenCL build%s %.2f s, %d C++ compile%s %.2f s",
                time.cl_builds, time.cl_builds == 1 ? "" : "s", time.cl_seconds, time.cpp_compiles,
                time.cpp_compiles == 1 ? "" : "s", time.cpp_seconds);
  std::string line = buf;
  if (const int cached = time.cl_cached + time.cpp_cached; cached > 0) {
    line += " (" + std::to_string(cached) + " of them from the verification cache)";
  }
  if (jobs > 1) line += " (summed over --jobs " + std::to_string(jobs) + ")";
  return line;
}

void check_device_build(const BuildCheck& check, const std::string& cl_rel, Document* doc,
                        std::vector<KernelRecord>* kernels, std::vector<Diagnostic>* diags) {
  bool first = true;
  std::string first_log;
  ClBuilder build = [&](const std::string& text, std::string* log) {
    const bool ok = check.build_cl(text, cl_rel, log);
    if (first && !ok) first_log = log->empty() ? "the OpenCL build fails" : *log;
    first = false;
    return ok;
  };
  IsolationResult iso = isolate_unbuildable_kernels(doc->text(), build, kernels);
  if (first_log.empty()) return;
  const LineMap map(*doc);
  bool any = false;
  for (const CompilerMessage& m : parse_compiler_messages(first_log)) {
    if (!is_error_message(m)) continue;
    if (m.file != fs::path(cl_rel).filename().string()) {  // in an included header
      diags->push_back(Diagnostic{codes::k_cl_build_failed, Severity::Error, m.file, m.line, m.col,
                                  "", "OpenCL build of " + cl_rel + " fails: " + m.message, ""});
      any = true;
      continue;
    }
    diags->push_back(build_diag(codes::k_cl_build_failed, m, cl_rel, map, "OpenCL build fails at"));
    any = true;
  }
  if (!any) {
    diags->push_back(Diagnostic{codes::k_cl_build_failed, Severity::Error, cl_rel, 0, 0, "",
                                "OpenCL build fails: " + first_line_of(first_log), ""});
  }
  if (!iso.failing.empty()) {
    std::string names;
    for (const std::string& k : iso.failing) names += (names.empty() ? "" : ", ") + k;
    diags->back().hint = "reported unsupported (the build fails with them): " + names;
  }
  if (iso.cl_text != doc->text()) {
    *doc = with_final_text(*doc, iso.cl_text, "check/build-isolation");
  }
}

void check_host_compile(const BuildCheck& check, const std::string& cpp_rel, const LineMap& map,
                        std::vector<Diagnostic>* diags,
                        std::map<std::string, std::string>* sdk_needed) {
  std::string output;
  if (check.compile_cpp(cpp_rel, &output)) return;
  if (output.compare(0, std::strlen(k_compiler_ended), k_compiler_ended) == 0) {
    // Crashed or killed at the time limit: that, not a partial output, is the error.
    diags->push_back(Diagnostic{codes::k_cpp_compile_failed, Severity::Error, cpp_rel, 0, 0, "",
                                "C++ compile of " + cpp_rel + " fails: " +
                                    first_line_of(output.substr(std::strlen(k_compiler_ended))),
                                ""});
    return;
  }
  const std::string prefix = check.out_prefix.empty() ? "" : check.out_prefix + "/";
  const std::vector<CompilerMessage> messages = parse_compiler_messages(output);
  for (const CompilerMessage& m : messages) {
    if (m.severity != "fatal error") continue;
    const std::string header = missing_header(m.message);
    const std::string sdk = header.empty() ? "" : sdk_of_header(header);
    if (sdk.empty()) continue;
    sdk_needed->emplace(sdk, header);
    return;
  }
  bool any = false;
  for (CompilerMessage m : messages) {
    if (!is_error_message(m)) continue;
    if (!prefix.empty() && m.file.compare(0, prefix.size(), prefix) == 0) {
      m.file = m.file.substr(prefix.size());
    }
    if (m.file == cpp_rel) {
      diags->push_back(build_diag(codes::k_cpp_compile_failed, m, cpp_rel, map,
                                  "C++ compile fails at"));
    } else {
      diags->push_back(Diagnostic{codes::k_cpp_compile_failed, Severity::Error, m.file, m.line,
                                  m.col, "", "C++ compile of " + cpp_rel + " fails: " + m.message,
                                  ""});
    }
    any = true;
  }
  if (!any) {
    diags->push_back(Diagnostic{codes::k_cpp_compile_failed, Severity::Error, cpp_rel, 0, 0, "",
                                "C++ compile fails: " + first_line_of(output), ""});
  }
}

}  // namespace gc2cl
