// One progress line on stderr ("gc2cl: translating 12/40 files, 8/30 builds"), thread-safe. On a
// terminal it is rewritten in place and erased at the end; elsewhere (--progress into a file or a
// pipe) each change is its own line. Hand-written: Debian packages no C++ progress-bar library
// (its progress bars are Go and Perl modules), and one line needs only "\r" and "\033[K".
#pragma once
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace gc2cl {

// Whether a command shows progress: `forced` (--progress) always, `quiet` (--quiet) never, else
// only when stderr is a terminal and the environment is no CI (CI set) or dumb terminal.
bool progress_wanted(bool forced, bool quiet);

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled, std::FILE* out = stderr);
  ~ProgressLine() { finish(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  bool enabled() const { return m_enabled; }
  // Shows `text` (without "gc2cl: "). On a terminal at most ~20 updates a second, except `urgent`
  // ones (the last of a stage), so a fast run spends nothing on redrawing.
  void show(const std::string& text, bool urgent = false);
  // Erases the line on a terminal; later output starts on a clean line.
  void finish();

 private:
  bool m_enabled;
  bool m_terminal;
  std::FILE* m_out;
  std::mutex m_mutex;
  std::string m_last;
  bool m_shown = false;
  std::chrono::steady_clock::time_point m_last_time{};
};

// translate's line: "translating 12/40 files (30%), 8/30 builds", from any thread.
class TranslateProgress {
 public:
  explicit TranslateProgress(bool enabled) : m_line(enabled) {}
  bool enabled() const { return m_line.enabled(); }
  void files(std::size_t done, std::size_t total);
  void builds(int done, int total);
  void finish() { m_line.finish(); }

 private:
  void render(bool urgent);
  ProgressLine m_line;
  std::mutex m_mutex;
  std::size_t m_files = 0, m_files_total = 0;
  int m_builds = 0, m_builds_total = 0;
};

}  // namespace gc2cl
