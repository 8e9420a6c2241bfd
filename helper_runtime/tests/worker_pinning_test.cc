// When the runtime pins PoCL's CPU workers (POCL_AFFINITY=1), through a fake environment and
// affinity mask: only where every CPU PoCL would pin a worker to is one the process may run on.
#include <catch2/catch.hpp>

#include <map>
#include <string>
#include <vector>

#include "worker_pinning.h"

namespace {
std::map<std::string, std::string> g_env;
const char* fake_getenv(const char* name) {
  auto it = g_env.find(name);
  return it == g_env.end() ? nullptr : it->second.c_str();
}
const std::vector<bool> k_cpus_0_1{true, true};
}  // namespace

TEST_CASE("pinned by default where the process may use every online CPU", "[pinning]") {
  g_env.clear();
  const gc2cl::WorkerPinning p = gc2cl::decide_worker_pinning(fake_getenv, true, k_cpus_0_1, 2);
  CHECK(p.pinned);
  CHECK(p.set_here);
  CHECK(p.reason == "worker i on CPU i, for 2 workers");
}

TEST_CASE("GC2CL_PIN_WORKERS=0 and the user's POCL_AFFINITY are left alone", "[pinning]") {
  g_env.clear();
  gc2cl::WorkerPinning p = gc2cl::decide_worker_pinning(fake_getenv, false, k_cpus_0_1, 2);
  CHECK_FALSE(p.pinned);
  CHECK_FALSE(p.set_here);
  CHECK(p.reason == "GC2CL_PIN_WORKERS=0");

  g_env = {{"POCL_AFFINITY", "0"}};
  p = gc2cl::decide_worker_pinning(fake_getenv, true, k_cpus_0_1, 2);
  CHECK_FALSE(p.pinned);
  CHECK_FALSE(p.set_here);
  CHECK(p.reason == "POCL_AFFINITY=0 set by the user");

  g_env = {{"POCL_AFFINITY", "1"}};
  p = gc2cl::decide_worker_pinning(fake_getenv, false, k_cpus_0_1, 2);
  CHECK(p.pinned);
  CHECK_FALSE(p.set_here);
}

TEST_CASE("not pinned where PoCL would pin a worker outside the affinity mask", "[pinning]") {
  g_env.clear();
  // taskset -c 1: CPU 0 is not the process's.
  gc2cl::WorkerPinning p = gc2cl::decide_worker_pinning(fake_getenv, true, {false, true}, 2);
  CHECK_FALSE(p.pinned);
  CHECK(p.reason == "CPU 0 is outside the process's affinity mask, and PoCL would pin worker 0 to it");

  // More workers asked of PoCL than CPUs exist.
  g_env = {{"POCL_MAX_PTHREAD_COUNT", "4"}};
  p = gc2cl::decide_worker_pinning(fake_getenv, true, k_cpus_0_1, 2);
  CHECK_FALSE(p.pinned);
  CHECK(p.reason == "CPU 2 is outside the process's affinity mask, and PoCL would pin worker 2 to it");

  g_env = {{"POCL_PTHREAD_MIN_THREADS", "3"}};
  p = gc2cl::decide_worker_pinning(fake_getenv, true, k_cpus_0_1, 2);
  CHECK_FALSE(p.pinned);

  g_env = {{"POCL_MAX_PTHREAD_COUNT", "two"}};
  p = gc2cl::decide_worker_pinning(fake_getenv, true, k_cpus_0_1, 2);
  CHECK_FALSE(p.pinned);

  // No mask could be read.
  g_env.clear();
  p = gc2cl::decide_worker_pinning(fake_getenv, true, {}, 2);
  CHECK_FALSE(p.pinned);
  CHECK(p.reason == "the process's affinity mask could not be read");
}

TEST_CASE("fewer workers than usable CPUs are not pinned", "[pinning]") {
  // One PoCL thread per process (as frenet_bench --cores-per-cluster 1 --clusters 1 runs it):
  // pinned, every such process would share CPU 0.
  g_env = {{"POCL_MAX_PTHREAD_COUNT", "1"}};
  gc2cl::WorkerPinning p = gc2cl::decide_worker_pinning(fake_getenv, true, k_cpus_0_1, 2);
  CHECK_FALSE(p.pinned);
  CHECK(p.reason == "1 worker for 2 CPUs: pinning would confine the process to CPUs 0-0");
  // A mask of exactly the workers' CPUs is pinned: nothing is confined further.
  p = gc2cl::decide_worker_pinning(fake_getenv, true, {true, false}, 2);
  CHECK(p.pinned);
  CHECK(p.reason == "worker i on CPU i, for 1 worker");
  g_env.clear();
  // taskset -c 0,1 on 4 CPUs: PoCL (hwloc) counts the 2 usable ones, which pinning keeps.
  p = gc2cl::decide_worker_pinning(fake_getenv, true, {true, true, false, false}, 4);
  CHECK(p.pinned);
  CHECK(p.reason == "worker i on CPU i, for 2 workers");
  g_env = {{"POCL_MAX_PTHREAD_COUNT", "2"}};
  p = gc2cl::decide_worker_pinning(fake_getenv, true, {true, true, true, true}, 4);
  CHECK_FALSE(p.pinned);
  CHECK(p.reason == "2 workers for 4 CPUs: pinning would confine the process to CPUs 0-1");
}
