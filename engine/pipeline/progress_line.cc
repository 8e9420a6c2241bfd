#include "pipeline/progress_line.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace gc2cl {

bool progress_wanted(bool forced, bool quiet) {
  if (forced) return true;
  if (quiet || isatty(STDERR_FILENO) == 0) return false;
  const char* ci = std::getenv("CI");
  const char* term = std::getenv("TERM");
  return (ci == nullptr || *ci == '\0') && (term == nullptr || std::strcmp(term, "dumb") != 0);
}

ProgressLine::ProgressLine(bool enabled, std::FILE* out)
    : m_enabled(enabled), m_terminal(enabled && isatty(fileno(out)) != 0), m_out(out) {}

void ProgressLine::show(const std::string& text, bool urgent) {
  if (!m_enabled) return;
  std::lock_guard<std::mutex> lock(m_mutex);
  if (text == m_last) return;
  const auto now = std::chrono::steady_clock::now();
  if (m_terminal && !urgent && m_shown && now - m_last_time < std::chrono::milliseconds(50)) return;
  m_last = text;
  m_last_time = now;
  m_shown = true;
  if (m_terminal) {
    std::fprintf(m_out, "\rgc2cl: %s\033[K", text.c_str());
  } else {
    std::fprintf(m_out, "gc2cl: %s\n", text.c_str());
  }
  std::fflush(m_out);
}

void ProgressLine::finish() {
  if (!m_enabled) return;
  std::lock_guard<std::mutex> lock(m_mutex);
  if (m_terminal && m_shown) {
    std::fprintf(m_out, "\r\033[K");
    std::fflush(m_out);
  }
  m_shown = false;
  m_last.clear();
}

void TranslateProgress::files(std::size_t done, std::size_t total) {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_files = done;
    m_files_total = total;
  }
  render(done == total);
}

void TranslateProgress::builds(int done, int total) {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_builds = done;
    m_builds_total = total;
  }
  render(done == total);
}

void TranslateProgress::render(bool urgent) {
  std::string text;
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    const std::size_t total = m_files_total > 0 ? m_files_total : 1;
    text = "translating " + std::to_string(m_files) + "/" + std::to_string(m_files_total) + " files (" +
           std::to_string(100 * m_files / total) + "%)";
    if (m_builds_total > 0) text += ", " + std::to_string(m_builds) + "/" + std::to_string(m_builds_total) + " builds";
  }
  m_line.show(text, urgent);
}

}  // namespace gc2cl
