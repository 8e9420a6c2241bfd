#include "worker_pinning.h"

#include <cstdlib>
#include <mutex>

#ifdef __linux__
#include <sched.h>
#include <unistd.h>
#endif

namespace gc2cl {
namespace {

// PoCL's pocl_get_int_option: the value as a number, or the fallback when unset. -1: not a number.
long pocl_int(EnvLookup lookup, const char* name, long fallback) {
  const char* v = lookup(name);
  if (!v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return (end == v || *end != '\0') ? -1 : n;
}

const char* real_getenv(const char* name) { return std::getenv(name); }

}  // namespace

WorkerPinning decide_worker_pinning(EnvLookup lookup, bool enabled, const std::vector<bool>& allowed,
                                    unsigned online_cpus) {
  WorkerPinning p;
  if (const char* v = lookup("POCL_AFFINITY")) {
    const std::string s = v;
    p.pinned = !s.empty() && s != "0";
    p.reason = "POCL_AFFINITY=" + s + " set by the user";
    return p;
  }
  if (!enabled) {
    p.reason = "GC2CL_PIN_WORKERS=0";
    return p;
  }
  long usable = 0;  // CPUs in the affinity mask
  for (bool a : allowed) usable += a ? 1 : 0;
  if (usable == 0) {
    p.reason = "the process's affinity mask could not be read";
    return p;
  }
  // PoCL starts max(POCL_MAX_PTHREAD_COUNT or its CPU count, POCL_PTHREAD_MIN_THREADS) workers. Its
  // CPU count is hwloc's, which holds the CPUs the process may use (at most the online ones).
  const long cpus = usable < static_cast<long>(online_cpus) ? usable : static_cast<long>(online_cpus);
  const long max_threads = pocl_int(lookup, "POCL_MAX_PTHREAD_COUNT", cpus);
  const long min_threads = pocl_int(lookup, "POCL_PTHREAD_MIN_THREADS", 1);
  if (max_threads < 0 || min_threads < 0) {
    p.reason = "POCL_MAX_PTHREAD_COUNT or POCL_PTHREAD_MIN_THREADS is not a number";
    return p;
  }
  const long workers = max_threads > min_threads ? max_threads : min_threads;
  if (workers < usable) {
    // Worker i goes to CPU i: fewer workers than usable CPUs would confine the process to the first
    // ones, and every process run that way (one PoCL thread per job, say) to the same CPUs.
    p.reason = std::to_string(workers) + (workers == 1 ? " worker" : " workers") + " for " + std::to_string(usable) +
               " CPUs: pinning would confine the process to CPUs 0-" + std::to_string(workers - 1);
    return p;
  }
  for (long cpu = 0; cpu < workers; ++cpu) {
    if (static_cast<size_t>(cpu) >= allowed.size() || !allowed[static_cast<size_t>(cpu)]) {
      p.reason = "CPU " + std::to_string(cpu) + " is outside the process's affinity mask, and PoCL would pin worker " +
                 std::to_string(cpu) + " to it";
      return p;
    }
  }
  p.pinned = true;
  p.set_here = true;
  p.reason = "worker i on CPU i, for " + std::to_string(workers) + (workers == 1 ? " worker" : " workers");
  return p;
}

const WorkerPinning& apply_worker_pinning(bool enabled) {
  static std::once_flag once;
  static WorkerPinning decision;
  std::call_once(once, [enabled] {
#ifdef __linux__
    std::vector<bool> allowed;
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) {
      for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) allowed.push_back(CPU_ISSET(cpu, &set) != 0);
    }
    const long online = sysconf(_SC_NPROCESSORS_ONLN);
    decision = decide_worker_pinning(real_getenv, enabled, allowed, online > 0 ? static_cast<unsigned>(online) : 1U);
    // Before any OpenCL call, under the runtime's lock: no other thread of the runtime reads the
    // environment now.
    if (decision.set_here) setenv("POCL_AFFINITY", "1", 0);
#else
    decision.reason = "not pinned on this system";
#endif
  });
  return decision;
}

}  // namespace gc2cl
