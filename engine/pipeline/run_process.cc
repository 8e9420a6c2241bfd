#include "pipeline/run_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace gc2cl {

double build_timeout_seconds() {
  const char* v = std::getenv("GC2CL_BUILD_TIMEOUT");
  if (v == nullptr || *v == '\0') return 120;
  char* end = nullptr;
  const double s = std::strtod(v, &end);
  return end != nullptr && *end == '\0' && std::isfinite(s) && s > 0 ? s : 120;
}

std::string describe_signal(int sig) {
  const char* name = strsignal(sig);
  return "signal " + std::to_string(sig) + (name != nullptr ? std::string(", ") + name : "");
}

std::string abnormal_end(const ProcessResult& r, const std::string& what) {
  if (r.timed_out) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", build_timeout_seconds());
    return what + " timed out after " + buf + " s (GC2CL_BUILD_TIMEOUT)";
  }
  if (r.signal != 0) return what + " crashed (" + describe_signal(r.signal) + ")";
  return "";
}

ProcessResult run_process(const std::vector<std::string>& argv, double timeout_s) {
  ProcessResult r;
  if (argv.empty()) return r;
  if (timeout_s <= 0) timeout_s = build_timeout_seconds();
  int fds[2];
  // Close-on-exec: a child started by another thread meanwhile must not hold the write end open
  // (this read would then wait for that child, not for this one).
  if (pipe2(fds, O_CLOEXEC) != 0) return r;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  // A group of its own, so that a timeout also ends what the driver started (cc1plus).
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // Messages in the C locale: plain quotes, the same bytes on every machine.
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "LC_ALL=", 7) != 0 && std::strncmp(*e, "LANGUAGE=", 9) != 0) {
      env_strings.emplace_back(*e);
    }
  }
  env_strings.emplace_back("LC_ALL=C");
  std::vector<char*> env;
  for (std::string& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, &attr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    return r;
  }
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));
  char buf[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      r.timed_out = true;
      kill(-pid, SIGKILL);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int n_ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (n_ready < 0 && errno == EINTR) continue;
    if (n_ready <= 0) continue;
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n > 0) r.output.append(buf, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.ran = !(WIFEXITED(status) && WEXITSTATUS(status) == 127);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (WIFSIGNALED(status) && !r.timed_out) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace gc2cl
