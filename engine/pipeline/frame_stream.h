// The framing between gc2cl and its OpenCL build workers (cl_worker_pool.h): each message is a
// decimal length, '\n', then that many bytes. Reads wait at most until a deadline, so a worker
// that hangs or dies mid-message is noticed; the worker's stderr is drained meanwhile (so that a
// chatty compiler never blocks on a full pipe) and dropped.
#pragma once
#include <chrono>
#include <string>
#include <vector>

namespace gc2cl {

using Deadline = std::chrono::steady_clock::time_point;

// Writes `frames` to the socket `fd` (MSG_NOSIGNAL: a dead reader is an error, not SIGPIPE).
bool write_frames(int fd, const std::vector<std::string>& frames);

class FrameReader {
 public:
  enum class End { Ok, Eof, Timeout, Bad };
  // `fd` the socket; `drain_fd` a pipe read and discarded while waiting (-1: none).
  explicit FrameReader(int fd, int drain_fd = -1) : m_fd(fd), m_drain(drain_fd) {}
  // The next frame, waiting until `deadline` (Deadline::max(): for ever).
  End read(std::string* frame, Deadline deadline);

 private:
  End fill(Deadline deadline);
  int m_fd;
  int m_drain;
  std::string m_buf;
};

}  // namespace gc2cl
