// A precompiled opencl_helper.h for the host compile check. Every emitted .cpp includes it first,
// and its <string>/<vector> are most of a `-fsyntax-only` compile (0.2 s of 0.3 s with GCC 12),
// so one precompiled copy, kept in a cache folder across runs, cuts each TU's check by half or
// more. GCC only: it finds NAME.h.gch in an include folder before NAME.h and itself refuses a PCH
// made with another compiler or other flags (then it reads the header as usual, so a wrong PCH
// can cost time but never change a result). The cache key covers the compiler, its version, the
// flags and the header's bytes, since GCC does not notice a header that changed.
#pragma once
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gc2cl {

class HelperPch {
 public:
  // `cxx_version`: the compiler's `--version` output; `flags`: the language flags of the check.
  HelperPch(std::string cxx, std::string cxx_version, std::string helper_include,
            std::vector<std::string> flags);
  ~HelperPch();
  HelperPch(const HelperPch&) = delete;
  HelperPch& operator=(const HelperPch&) = delete;
  // Finds or makes the PCH on a thread of its own, so that a first run overlaps it with the
  // device builds (dir() then waits for it). `make`: false uses a cached PCH only (an export
  // with one TU to check gains nothing from precompiling).
  void prepare_async(bool make);
  // The folder holding opencl_helper.h.gch, to go first among the -I folders; "" when there is
  // none (not GCC, no cache folder, the precompile failed). Made on the first call, from any thread.
  const std::string& dir();

 private:
  std::string make() const;
  std::string m_cxx, m_version, m_include;
  std::vector<std::string> m_flags;
  bool m_make = true;
  std::once_flag m_once;
  std::string m_dir;
  std::thread m_preparer;
};

}  // namespace gc2cl
