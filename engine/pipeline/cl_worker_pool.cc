#include "pipeline/cl_worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "pipeline/cl_build_worker.h"
#include "pipeline/frame_stream.h"
#include "pipeline/run_process.h"

extern char** environ;

namespace gc2cl {

struct ClWorkerPool::Worker {
  pid_t pid = -1;
  int sock = -1;  // requests and answers
  int err = -1;   // its stderr, drained and dropped (PoCL's "N warnings generated.")
  std::unique_ptr<FrameReader> reader;
  std::string hello[4];  // ready|unavailable|nomatch, why, device name, identity

  // Ends the worker: closing its socket makes an idle one exit; one still there after 2 s is killed.
  ~Worker() {
    if (sock >= 0) close(sock);
    if (pid > 0) {
      int status = 0;
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
      while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
          kill(pid, SIGKILL);
          while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
          }
          break;
        }
        pollfd p{err, POLLIN, 0};  // keep draining, so that its last words never block it
        if (err >= 0 && poll(&p, 1, 20) > 0) {
          char buf[4096];
          if (read(err, buf, sizeof buf) <= 0) {
            close(err);
            err = -1;
          }
        } else if (err < 0) {
          usleep(1000);  // its stderr closed: it is exiting, reaped within a few ms
        }
      }
    }
    if (err >= 0) close(err);
  }
  // The status it ended with (it is dead or about to be: its socket closed or it was killed).
  int reap() {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    pid = -1;
    return status;
  }
};

namespace {

Deadline after(double seconds) {
  return std::chrono::steady_clock::now() +
         std::chrono::milliseconds(static_cast<long long>(seconds * 1000));
}

// A descriptor moved above the ones a child is given (0-3), close-on-exec.
int high_fd(int fd) {
  const int moved = fcntl(fd, F_DUPFD_CLOEXEC, 10);
  close(fd);
  return moved;
}

std::string timeout_text(double s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

ClWorkerPool::ClWorkerPool(std::vector<std::string> worker_argv, int max_workers, double timeout_s)
    : m_argv(std::move(worker_argv)), m_max(std::max(1, max_workers)), m_timeout_s(timeout_s) {}

ClWorkerPool::~ClWorkerPool() {
  for (auto& w : m_idle) {  // all told to stop first, so that they end together
    close(w->sock);
    w->sock = -1;
  }
  m_idle.clear();
}

std::unique_ptr<ClWorkerPool::Worker> ClWorkerPool::spawn(std::string* why) {
  int sv[2], ev[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    *why = "socketpair failed";
    return nullptr;
  }
  if (pipe2(ev, O_CLOEXEC) != 0) {
    close(sv[0]);
    close(sv[1]);
    *why = "pipe failed";
    return nullptr;
  }
  auto w = std::make_unique<Worker>();
  w->sock = high_fd(sv[0]);
  w->err = high_fd(ev[0]);
  const int child_sock = high_fd(sv[1]), child_err = high_fd(ev[1]);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, child_sock, 3);
  posix_spawn_file_actions_adddup2(&actions, child_err, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, child_err, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const std::string& a : m_argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(child_sock);
  close(child_err);
  if (rc != 0) {
    *why = "cannot run " + m_argv[0] + ": " + std::strerror(rc);
    return nullptr;
  }
  w->pid = pid;
  // A worker stuck reading a request (it never is) cannot block gc2cl past the limit either.
  timeval tv{static_cast<time_t>(m_timeout_s), 0};
  setsockopt(w->sock, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  w->reader = std::make_unique<FrameReader>(w->sock, w->err);
  const Deadline deadline = after(m_timeout_s);
  std::string hello;
  bool ok = w->reader->read(&hello, deadline) == FrameReader::End::Ok && hello == k_cl_worker_hello;
  for (std::string& field : w->hello)
    ok = ok && w->reader->read(&field, deadline) == FrameReader::End::Ok;
  if (!ok) {
    kill(pid, SIGKILL);
    const int status = w->reap();
    *why = WIFSIGNALED(status) && WTERMSIG(status) != SIGKILL
               ? "the OpenCL build worker crashed at start (" + describe_signal(WTERMSIG(status)) + ")"
               : "the OpenCL build worker did not start";
    return nullptr;
  }
  return w;
}

void ClWorkerPool::start() {
  std::call_once(m_started, [this] {
    std::string why;
    std::unique_ptr<Worker> w = spawn(&why);
    if (w == nullptr) {
      m_why = why;
      return;
    }
    m_ready = w->hello[0] == "ready";
    m_no_match = w->hello[0] == "nomatch";
    m_why = w->hello[1];
    m_identity = w->hello[3];
    if (!m_ready) return;  // w ends here: no builds will be asked for
    std::lock_guard<std::mutex> lock(m_mutex);
    ++m_live;
    m_idle.push_back(std::move(w));
  });
}

bool ClWorkerPool::available() {
  start();
  return m_ready;
}

const std::string& ClWorkerPool::unavailable_reason() {
  start();
  return m_why;
}

const std::string& ClWorkerPool::identity() {
  start();
  return m_identity;
}

bool ClWorkerPool::selector_unmatched() {
  start();
  return m_no_match;
}

std::unique_ptr<ClWorkerPool::Worker> ClWorkerPool::take() {
  std::unique_lock<std::mutex> lock(m_mutex);
  m_freed.wait(lock, [this] { return !m_idle.empty() || m_live < m_max; });
  if (!m_idle.empty()) {
    std::unique_ptr<Worker> w = std::move(m_idle.back());
    m_idle.pop_back();
    return w;
  }
  ++m_live;  // a new one, started outside the lock
  return nullptr;
}

void ClWorkerPool::give_back(std::unique_ptr<Worker> w) {
  std::lock_guard<std::mutex> lock(m_mutex);
  if (w != nullptr) m_idle.push_back(std::move(w));
  else --m_live;
  m_freed.notify_one();
}

ClBuildOutcome ClWorkerPool::build(const std::string& text, const std::string& options) {
  ClBuildOutcome out;
  start();
  if (!m_ready) {
    out.abnormal = true;
    out.log = "the OpenCL device could not be started: " + m_why;
    return out;
  }
  std::unique_ptr<Worker> w = take();
  if (w == nullptr) {
    std::string why;
    w = spawn(&why);
    if (w == nullptr || w->hello[0] != "ready") {
      give_back(nullptr);
      out.abnormal = true;
      out.log = w == nullptr ? why : "the OpenCL device could not be started: " + w->hello[1];
      return out;
    }
  }
  const Deadline deadline = after(m_timeout_s);
  std::string status;
  FrameReader::End end = FrameReader::End::Bad;
  if (write_frames(w->sock, {options, text})) {
    end = w->reader->read(&status, deadline);
    if (end == FrameReader::End::Ok) end = w->reader->read(&out.log, deadline);
  }
  if (end == FrameReader::End::Ok && (status == "ok" || status == "fail")) {
    out.ok = status == "ok";
    give_back(std::move(w));
    return out;
  }
  // The worker died, hung or talked nonsense: this build failed; a new worker takes its place.
  out.abnormal = true;
  out.log.clear();
  if (end != FrameReader::End::Eof) kill(w->pid, SIGKILL);  // hung or confused: it goes
  const int wstatus = w->reap();
  if (end == FrameReader::End::Timeout) {
    out.log = "the OpenCL compiler timed out after " + timeout_text(m_timeout_s) +
              " s (GC2CL_BUILD_TIMEOUT)";
  } else if (WIFSIGNALED(wstatus) && !(end != FrameReader::End::Eof && WTERMSIG(wstatus) == SIGKILL)) {
    out.log = "the OpenCL compiler crashed (" + describe_signal(WTERMSIG(wstatus)) + ")";
  } else if (WIFEXITED(wstatus)) {
    out.log = "the OpenCL build worker exited (status " + std::to_string(WEXITSTATUS(wstatus)) + ")";
  } else {
    out.log = "the OpenCL build worker stopped answering";
  }
  w.reset();
  give_back(nullptr);
  return out;
}

std::vector<std::string> cl_worker_argv(const std::string& device_selector) {
  // The running binary itself, even when its file was replaced since it started.
  std::vector<std::string> argv = {"/proc/self/exe", k_cl_worker_command};
  if (!device_selector.empty()) argv.push_back(device_selector);
  return argv;
}

}  // namespace gc2cl

extern "C" int gc2cl_serve_as_cl_worker(int argc, char** argv) {
  // "PROGRAM __cl-build-worker [DEVICE-SELECTOR]"
  if ((argc != 2 && argc != 3) || std::strcmp(argv[1], gc2cl::k_cl_worker_command) != 0) return -1;
  return gc2cl::run_cl_build_worker(argc == 3 ? argv[2] : "");
}
