#include "doctor/host_tools.h"

#include <cstdlib>

#include "pipeline/build_check.h"

#ifndef GC2CL_LIBRARY_EMULATIONS
#define GC2CL_LIBRARY_EMULATIONS ""
#endif

namespace gc2cl {
namespace {

std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

}  // namespace

HostCompiler host_compiler() {
  HostCompiler c;
  const char* env = std::getenv("CXX");
  c.from_env = env != nullptr && *env != '\0';
  c.command = c.from_env ? env : "c++";
  const ProcessResult r = run_process({c.command, "--version"});
  c.found = r.ran && r.status == 0;
  if (c.found) c.version = first_line(r.output);
  return c;
}

std::vector<OptionalLibrary> optional_libraries(const HostCompiler& compiler) {
  // GC2CL_LIBRARY_EMULATIONS: "ARCHIVE,-lSYSTEM|..." for each emulation this build made.
  const std::string built = GC2CL_LIBRARY_EMULATIONS;
  std::vector<OptionalLibrary> out = {
      {"CLBlast", "clblast", "gc2cl::blas (cuBLAS calls)", false, false, ""},
      {"clFFT", "clFFT", "gc2cl::fft (cuFFT calls)", false, false, ""},
      {"LAPACKE", "lapacke", "gc2cl::solver (cuSOLVER calls)", false, false, ""},
      {"FFTW", "fftw3", "verify's CPU reference of cuFFT calls", false, false, ""},
  };
  for (OptionalLibrary& lib : out) {
    lib.emulation_built = built.find(",-l" + lib.library + "|") != std::string::npos;
    if (!compiler.found) continue;
    const ProcessResult r = run_process({compiler.command, "-print-file-name=lib" + lib.library + ".so"});
    const std::string path = first_line(r.output);
    lib.found = r.ran && r.status == 0 && path.find('/') != std::string::npos;
    if (lib.found) lib.path = path;
  }
  return out;
}

}  // namespace gc2cl
