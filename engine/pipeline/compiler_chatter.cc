#include "pipeline/compiler_chatter.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

namespace gc2cl {

namespace {

// Skips a decimal number at `p`; npos when there is none.
std::size_t skip_number(const std::string& s, std::size_t p) {
  const std::size_t b = p;
  while (p < s.size() && s[p] >= '0' && s[p] <= '9') ++p;
  return p == b ? std::string::npos : p;
}

// "N warning" / "N error" with an optional plural 's', at `p`; the position after it or npos.
std::size_t skip_count(const std::string& s, std::size_t p) {
  p = skip_number(s, p);
  if (p == std::string::npos) return p;
  for (const std::string word : {" warning", " error"}) {
    if (s.compare(p, word.size(), word) != 0) continue;
    p += word.size();
    if (p < s.size() && s[p] == 's') ++p;
    return p;
  }
  return std::string::npos;
}

void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

}  // namespace

bool is_compiler_summary_line(const std::string& line) {
  std::size_t p = skip_count(line, 0);
  if (p == std::string::npos) return false;
  if (line.compare(p, 5, " and ") == 0) {
    p = skip_count(line, p + 5);
    if (p == std::string::npos) return false;
  }
  return line.compare(p, std::string::npos, " generated.") == 0;
}

CompilerChatterFilter::CompilerChatterFilter() {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return;
  std::fflush(stderr);
  m_saved = fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
  if (m_saved < 0 || dup2(fds[1], STDERR_FILENO) < 0) {
    if (m_saved >= 0) close(m_saved);
    m_saved = -1;
    close(fds[0]);
    close(fds[1]);
    return;
  }
  close(fds[1]);  // fd 2 is now the pipe's only write end
  m_read = fds[0];
  m_reader = std::thread([this] { forward(); });
}

CompilerChatterFilter::~CompilerChatterFilter() {
  if (m_saved < 0) return;
  std::fflush(stderr);
  dup2(m_saved, STDERR_FILENO);  // closes the write end: the reader sees the end of the pipe
  m_reader.join();
  close(m_read);
  close(m_saved);
}

void CompilerChatterFilter::forward() {
  std::string pending;  // an incomplete line that may still become a summary
  char buf[4096];
  for (;;) {
    const ssize_t n = read(m_read, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    pending.append(buf, static_cast<std::size_t>(n));
    std::size_t start = 0;
    for (std::size_t nl; (nl = pending.find('\n', start)) != std::string::npos; start = nl + 1) {
      const std::string line = pending.substr(start, nl - start);
      if (!is_compiler_summary_line(line)) write_all(m_saved, pending.data() + start, nl + 1 - start);
    }
    pending.erase(0, start);
    // Only a line starting with a digit can become a summary: anything else (a progress line
    // ending in '\r') is passed on at once.
    if (!pending.empty() && !(pending[0] >= '0' && pending[0] <= '9')) {
      write_all(m_saved, pending.data(), pending.size());
      pending.clear();
    }
  }
  if (!pending.empty() && !is_compiler_summary_line(pending)) {
    write_all(m_saved, pending.data(), pending.size());
  }
}

}  // namespace gc2cl
