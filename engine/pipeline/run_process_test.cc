// run_process's ends besides a normal exit: a crash (a signal) and the time limit.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>

#include "pipeline/run_process.h"

using namespace gc2cl;

TEST_CASE("run_process reports a child killed by a signal", "[check]") {
  const ProcessResult r = run_process({"sh", "-c", "echo before; kill -SEGV $$"});
  CHECK(r.ran);
  CHECK(r.signal == 11);
  CHECK_FALSE(r.timed_out);
  CHECK(r.output == "before\n");
  CHECK(abnormal_end(r, "the C++ compiler").rfind("the C++ compiler crashed (signal 11", 0) == 0);
}

TEST_CASE("run_process kills a child at the time limit, its children too", "[check]") {
  const auto start = std::chrono::steady_clock::now();
  // The grandchild holds the pipe open: only killing the whole group ends the read.
  const ProcessResult r = run_process({"sh", "-c", "sleep 30 & sleep 30"}, 0.3);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(r.timed_out);
  CHECK(r.signal == 0);
  CHECK(took < 5);
  CHECK(abnormal_end(r, "the C++ compiler").rfind("the C++ compiler timed out after", 0) == 0);
  CHECK(abnormal_end(run_process({"true"}), "x").empty());
}

TEST_CASE("GC2CL_BUILD_TIMEOUT sets the build limit; nonsense keeps the default", "[check]") {
  setenv("GC2CL_BUILD_TIMEOUT", "7.5", 1);
  CHECK(build_timeout_seconds() == 7.5);
  setenv("GC2CL_BUILD_TIMEOUT", "-1", 1);
  CHECK(build_timeout_seconds() == 120);
  setenv("GC2CL_BUILD_TIMEOUT", "soon", 1);
  CHECK(build_timeout_seconds() == 120);
  unsetenv("GC2CL_BUILD_TIMEOUT");
  CHECK(build_timeout_seconds() == 120);
}
