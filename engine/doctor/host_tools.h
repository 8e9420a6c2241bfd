// The host side `gc2cl doctor` reports: the C++ compiler translate and verify call, and the
// optional libraries helper_runtime's emulations link (found as the linker would: -print-file-name).
#pragma once
#include <string>
#include <vector>

namespace gc2cl {

struct HostCompiler {
  std::string command;        // $CXX, or c++
  bool from_env = false;      // $CXX was set
  bool found = false;
  std::string version;        // the first line of `COMMAND --version`
};
HostCompiler host_compiler();

struct OptionalLibrary {
  std::string name;           // "CLBlast"
  std::string library;        // the linker's name: "clblast" (-lclblast)
  std::string used_for;       // "gc2cl::blas (cuBLAS calls)"
  bool emulation_built = false;  // this gc2cl links translations with its emulation
  bool found = false;         // lib<library>.so is where the compiler looks
  std::string path;
};
// CLBlast, clFFT, LAPACKE (helper_runtime/CMakeLists.txt) and FFTW (verify's cuFFT reference).
std::vector<OptionalLibrary> optional_libraries(const HostCompiler& compiler);

}  // namespace gc2cl
