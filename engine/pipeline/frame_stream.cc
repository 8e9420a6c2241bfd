#include "pipeline/frame_stream.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace gc2cl {

namespace {
constexpr std::size_t k_max_frame = std::size_t{1} << 31;  // a corrupt length, not a big text
}  // namespace

bool write_frames(int fd, const std::vector<std::string>& frames) {
  std::string out;
  for (const std::string& f : frames) out += std::to_string(f.size()) + "\n" + f;
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = send(fd, out.data() + done, out.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

FrameReader::End FrameReader::fill(Deadline deadline) {
  for (;;) {
    int wait_ms = -1;
    if (deadline != Deadline::max()) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) return End::Timeout;
      wait_ms = static_cast<int>(std::min<long long>(left, 1 << 30));
    }
    pollfd p[2] = {{m_fd, POLLIN, 0}, {m_drain, POLLIN, 0}};
    const int n_ready = poll(p, m_drain >= 0 ? 2 : 1, wait_ms);
    if (n_ready < 0 && errno == EINTR) continue;
    if (n_ready < 0) return End::Bad;
    char buf[65536];
    if (m_drain >= 0 && (p[1].revents & (POLLIN | POLLHUP)) != 0) {
      if (::read(m_drain, buf, sizeof buf) <= 0) m_drain = -1;  // closed: stop watching it
    }
    if ((p[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      const ssize_t n = ::read(m_fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return End::Eof;
      m_buf.append(buf, static_cast<std::size_t>(n));
      return End::Ok;
    }
  }
}

FrameReader::End FrameReader::read(std::string* frame, Deadline deadline) {
  for (;;) {
    const std::size_t nl = m_buf.find('\n');
    if (nl != std::string::npos) {
      if (nl == 0 || nl > 12 || m_buf.find_first_not_of("0123456789") < nl) return End::Bad;
      const std::size_t size = std::stoull(m_buf.substr(0, nl));
      if (size > k_max_frame) return End::Bad;
      if (m_buf.size() - nl - 1 >= size) {
        *frame = m_buf.substr(nl + 1, size);
        m_buf.erase(0, nl + 1 + size);
        return End::Ok;
      }
    } else if (m_buf.size() > 12) {
      return End::Bad;
    }
    const End e = fill(deadline);
    if (e != End::Ok) return e;
  }
}

}  // namespace gc2cl
