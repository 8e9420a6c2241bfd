// PoCL's compiler prints its summary ("3 warnings generated.") on the process's stderr during
// clBuildProgram; the build log is what gc2cl reports, so that line is noise. While a
// CompilerChatterFilter lives, fd 2 feeds a pipe whose reader thread passes every line on to the
// real stderr except those summaries. One filter per run, so device builds may run in parallel
// (silencing fd 2 around each build would race between threads).
#pragma once
#include <string>
#include <thread>

namespace gc2cl {

// "N warning(s) generated.", "N error(s) generated.", "N warning(s) and M error(s) generated."
bool is_compiler_summary_line(const std::string& line);

class CompilerChatterFilter {
 public:
  CompilerChatterFilter();   // when the pipe cannot be made, stderr is left as it is
  ~CompilerChatterFilter();  // restores fd 2 and forwards what is still buffered
  CompilerChatterFilter(const CompilerChatterFilter&) = delete;
  CompilerChatterFilter& operator=(const CompilerChatterFilter&) = delete;

 private:
  void forward();
  int m_saved = -1;  // the real stderr
  int m_read = -1;
  int m_write = -1;
  std::thread m_reader;
};

}  // namespace gc2cl
