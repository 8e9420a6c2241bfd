// Writing an out-dir safely: every file goes into a temp folder beside OUT, which is renamed into
// place at the end, so a failure never leaves a half-written OUT; a previous OUT made by gc2cl is
// replaced only after the new one is complete. Also the checks that refuse a dangerous OUT.
#pragma once
#include <string>
#include <vector>

#include "diagnostic.h"
#include "translate/build_files.h"

namespace gc2cl {

// Refuses OUT equal to EXPORT, inside it, containing it, an existing non-folder, or an existing
// non-empty folder without gc2cl-report.json (unless `force`). Empty vector = fine.
std::vector<Diagnostic> check_out_dir(const std::string& export_dir, const std::string& out_dir,
                                      bool force);

// Streams files into a temporary folder beside OUT; commit() renames it into place (replacing a
// previous OUT only then), abort() removes it. Every call returns "" or an error message.
// Testing aid: GC2CL_FAULT_WRITE_AFTER=N makes the (N+1)-th file write fail.
class OutDirWriter {
 public:
  OutDirWriter() = default;
  OutDirWriter(const OutDirWriter&) = delete;
  OutDirWriter& operator=(const OutDirWriter&) = delete;
  ~OutDirWriter() { abort(); }
  std::string begin(const std::string& out_dir);
  std::string write(const OutputFile& file);
  std::string commit();
  void abort();
  const std::string& tmp_dir() const { return m_tmp; }  // where files go until commit()

 private:
  std::string m_out_dir;
  std::string m_named;  // OUT without a trailing separator
  std::string m_tmp;    // "" when not started or finished
  int m_written = 0;
  int m_fail_after = -1;
};

// Refuses a side file (--report, --diff) inside the export folder or equal to it (the input is
// never modified) or naming an existing folder. `option` names the flag in the message.
std::vector<Diagnostic> check_side_file(const std::string& export_dir, const std::string& path,
                                        const std::string& option);

// Writes `files` as the new content of `out_dir` (OutDirWriter in one go). "" or an error.
// Testing aid: GC2CL_FAULT_WRITE_AFTER=N makes the (N+1)-th file write fail.
std::string write_out_dir(const std::string& out_dir, const std::vector<OutputFile>& files);

// Writes one file through a temp file in the same folder renamed into place. "" or an error.
std::string write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace gc2cl
