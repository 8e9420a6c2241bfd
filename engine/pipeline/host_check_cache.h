// The host compile check (`c++ -fsyntax-only`) through the verification cache, in ccache's
// "direct mode": the entry is found by the compiler's identity, the flags, the .cpp's bytes and
// the names of every file in OUT; it holds the files the compiler read (its -MD list, or -M -MG's
// when the compile stopped) with a 128-bit digest of each, the header names that were absent
// from the search folders (a missing SDK header) and the places where a new header would shadow a
// found one; it is used only while every digest matches and every such place is still empty.
#pragma once
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "pipeline/build_check.h"
#include "pipeline/verify_cache.h"

namespace gc2cl {

struct HostCheckResult {
  ProcessResult process;
  bool cached = false;
};

class HostCheckCache {
 public:
  // `compiler`: the compiler's resolved identity (host_compiler_identity).
  HostCheckCache(const VerifyCache& cache, std::string compiler);
  // Runs `argv` (a -fsyntax-only compile of `cpp` under `out_dir`, with -I folders among its
  // arguments; `extra` makes arguments that cannot change the outcome, e.g. a PCH folder, asked for
  // only when the compile runs) unless a
  // cache entry proves its outcome. Safe from several threads. One object serves one run: the
  // files it has hashed are taken not to change until it is destroyed.
  HostCheckResult check(const std::vector<std::string>& argv,
                        const std::function<std::vector<std::string>()>& extra,
                        const std::string& out_dir, const std::string& cpp) const;

 private:
  bool manifest_holds(const std::string& text, const std::string& abs_out) const;
  std::string digest_of(const std::string& path) const;  // "" when it cannot be read
  bool exists_now(const std::string& path) const;

  const VerifyCache& m_cache;
  std::string m_compiler;
  mutable std::mutex m_mutex;
  mutable std::map<std::string, std::string> m_digests;
  mutable std::map<std::string, bool> m_exists;
};

// The compiler's identity for keys: its resolved path, the size, mtime and inode of that file and
// its `--version` output.
std::string host_compiler_identity(const std::string& cxx, const std::string& version_output);

// `CXX --version`, kept in the cache under the resolved compiler's path, size, mtime and inode
// (ccache's default compiler check): a verified run then starts no process at all when every
// result is cached.
ProcessResult compiler_version(const VerifyCache& cache, const std::string& cxx);

// The files listed in a make dependency file after the target ("a.o: x.cpp y.h \").
std::vector<std::string> parse_depfile(const std::string& text);

}  // namespace gc2cl
