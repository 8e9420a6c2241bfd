// The OpenCL builds of verification, run in a few worker processes (cl_build_worker.h) rather
// than in gc2cl: a compiler that crashes, overflows its stack or hangs ends that one build with
// a reason ("the OpenCL compiler crashed (signal 11, Segmentation fault)"), the worker is
// replaced, and the rest of the export goes on. Up to `max_workers` builds run at once (--jobs);
// workers start on first use, so a run whose every build the cache holds starts none.
#pragma once
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace gc2cl {

struct ClBuildOutcome {
  bool ok = false;
  bool abnormal = false;  // crashed, timed out or the worker failed: not a result to cache
  std::string log;        // the build log, or the reason when abnormal
};

class ClWorkerPool {
 public:
  // `worker_argv` starts one worker (cl_worker_argv() for this executable). Each build, and each
  // worker's start, may take `timeout_s` seconds.
  ClWorkerPool(std::vector<std::string> worker_argv, int max_workers, double timeout_s);
  ~ClWorkerPool();
  ClWorkerPool(const ClWorkerPool&) = delete;
  ClWorkerPool& operator=(const ClWorkerPool&) = delete;

  // These start the first worker (once, from any thread) and tell what device it found.
  bool available();
  const std::string& unavailable_reason();
  const std::string& identity();  // as ClDeviceCompiler::identity()
  // The --device selector matched no device (unavailable_reason() lists the devices).
  bool selector_unmatched();

  // Builds `text` in a free worker. Safe from several threads at once.
  ClBuildOutcome build(const std::string& text, const std::string& options);

 private:
  struct Worker;
  std::unique_ptr<Worker> spawn(std::string* why);
  void start();
  std::unique_ptr<Worker> take();
  void give_back(std::unique_ptr<Worker> w);  // nullptr: it died

  const std::vector<std::string> m_argv;
  const int m_max;
  const double m_timeout_s;
  std::once_flag m_started;
  bool m_ready = false;
  bool m_no_match = false;
  std::string m_why, m_identity;
  std::mutex m_mutex;
  std::condition_variable m_freed;
  std::vector<std::unique_ptr<Worker>> m_idle;
  int m_live = 0;  // started and not ended: idle or building
};

// {this executable, "__cl-build-worker"[, the --device selector]}.
std::vector<std::string> cl_worker_argv(const std::string& device_selector = "");

}  // namespace gc2cl

// Runs the worker when `argv` asks for it ("PROGRAM __cl-build-worker"), returning its exit
// status; -1 otherwise. Every executable that may start workers starts itself, so its main
// calls this first: gc2cl's, and the unit tests' (tests/catch_main.cc, through a weak reference,
// so that test executables without the pool do not need the engine).
extern "C" int gc2cl_serve_as_cl_worker(int argc, char** argv);
