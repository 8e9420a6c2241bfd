// Running a compiler as a child process, with a time limit: a compiler that crashes or hangs on
// hostile input becomes a result to report (the signal, the limit), never a hang of gc2cl.
#pragma once
#include <string>
#include <vector>

namespace gc2cl {

struct ProcessResult {
  bool ran = false;        // false: it could not be started (no such program)
  int status = -1;         // the exit status, or 128 + the signal that ended it
  int signal = 0;          // the signal that ended it (0: it exited)
  bool timed_out = false;  // killed after the time limit
  std::string output;      // stdout and stderr together
};

// Runs `argv` (argv[0] looked up in PATH), capturing stdout and stderr, with messages in the C
// locale. It is killed after `timeout_s` seconds (0: the build limit, build_timeout_seconds()).
ProcessResult run_process(const std::vector<std::string>& argv, double timeout_s = 0);

// The per-build time limit in seconds: GC2CL_BUILD_TIMEOUT, default 120 (a number > 0).
double build_timeout_seconds();

// "the C++ compiler crashed (signal 11, Segmentation fault)" or "the C++ compiler timed out
// after 120 s" for `what` = "the C++ compiler"; "" when the process ended on its own.
std::string abnormal_end(const ProcessResult& r, const std::string& what);

// "signal 11, Segmentation fault"
std::string describe_signal(int sig);

}  // namespace gc2cl
