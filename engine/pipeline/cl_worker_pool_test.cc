// The worker pool against fake workers (sh scripts speaking the protocol of cl_build_worker.h):
// a worker that crashes, hangs or never starts fails that one build with a reason, and the next
// build gets a fresh worker.
#include <catch2/catch.hpp>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/cl_worker_pool.h"
#include "pipeline/frame_stream.h"

#include <sys/socket.h>
#include <unistd.h>

using namespace gc2cl;

namespace {

// "gc2cl-cl-worker 1", "ready", "", "fake", "" as frames, on fd 3.
const std::string k_hello = "ulimit -c 0; printf '17\\ngc2cl-cl-worker 15\\nready0\\n4\\nfake0\\n' >&3; ";

std::vector<std::string> fake(const std::string& then) { return {"/bin/sh", "-c", k_hello + then}; }

}  // namespace

TEST_CASE("a worker that answers gives the build's result", "[check][worker]") {
  ClWorkerPool pool(fake("read -r x <&3; printf '4\\nfail9\\nbad thing' >&3; cat <&3 >/dev/null"), 1, 10);
  REQUIRE(pool.available());
  const ClBuildOutcome o = pool.build("kernel void k() {}", "-cl-std=CL1.2");
  CHECK_FALSE(o.ok);
  CHECK_FALSE(o.abnormal);
  CHECK(o.log == "bad thing");
}

TEST_CASE("a worker that crashes fails that build and is replaced", "[check][worker]") {
  ClWorkerPool pool(fake("read -r x <&3; kill -SEGV $$"), 2, 10);
  REQUIRE(pool.available());
  std::vector<ClBuildOutcome> out(4);
  std::vector<std::thread> threads;
  for (ClBuildOutcome& o : out) threads.emplace_back([&pool, &o] { o = pool.build("x", ""); });
  for (std::thread& t : threads) t.join();
  for (const ClBuildOutcome& o : out) {
    CHECK_FALSE(o.ok);
    CHECK(o.abnormal);
    CHECK(o.log.rfind("the OpenCL compiler crashed (signal 11", 0) == 0);
  }
}

TEST_CASE("a worker that hangs is killed at the time limit", "[check][worker]") {
  ClWorkerPool pool(fake("read -r x <&3; sleep 30"), 1, 0.5);
  REQUIRE(pool.available());
  const auto start = std::chrono::steady_clock::now();
  const ClBuildOutcome o = pool.build("x", "");
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 5);
  CHECK(o.abnormal);
  CHECK(o.log == "the OpenCL compiler timed out after 0.5 s (GC2CL_BUILD_TIMEOUT)");
}

TEST_CASE("a worker that cannot start leaves the device unavailable", "[check][worker]") {
  ClWorkerPool dies({"/bin/sh", "-c", "exit 3"}, 1, 5);
  CHECK_FALSE(dies.available());
  CHECK(dies.unavailable_reason() == "the OpenCL build worker did not start");
  ClWorkerPool missing({"/nonexistent/gc2cl-worker"}, 1, 5);
  CHECK_FALSE(missing.available());
  ClWorkerPool no_device(
      {"/bin/sh", "-c", "printf '17\\ngc2cl-cl-worker 111\\nunavailable9\\nno device0\\n0\\n' >&3"}, 1, 5);
  CHECK_FALSE(no_device.available());
  CHECK(no_device.unavailable_reason() == "no device");
}

TEST_CASE("frames: a corrupt length is refused, not trusted", "[check][worker]") {
  int sv[2];
  REQUIRE(socketpair(AF_UNIX, SOCK_STREAM, 0, sv) == 0);
  REQUIRE(write_frames(sv[0], {"abc", ""}));
  FrameReader r(sv[1]);
  std::string f;
  const Deadline soon = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  CHECK(r.read(&f, soon) == FrameReader::End::Ok);
  CHECK(f == "abc");
  CHECK(r.read(&f, soon) == FrameReader::End::Ok);
  CHECK(f.empty());
  CHECK(r.read(&f, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)) ==
        FrameReader::End::Timeout);
  REQUIRE(send(sv[0], "x9\n", 3, 0) == 3);
  CHECK(r.read(&f, soon) == FrameReader::End::Bad);
  close(sv[0]);
  close(sv[1]);
}

TEST_CASE("this test executable serves as its own worker, as gc2cl does", "[check][worker]") {
  ClWorkerPool self(cl_worker_argv(), 1, 120);
  if (!self.available()) {
    CHECK(self.unavailable_reason() != "the OpenCL build worker did not start");
    WARN("no OpenCL device: " + self.unavailable_reason());
    return;
  }
  CHECK_FALSE(self.identity().empty());
  ClBuildOutcome ok = self.build("kernel void k(global float* x) { x[0] = 1.0f; }", "-cl-std=CL1.2");
  CHECK(ok.ok);
  CHECK_FALSE(ok.abnormal);
  ClBuildOutcome bad = self.build("kernel void k() { undeclared = 1; }", "-cl-std=CL1.2");
  CHECK_FALSE(bad.ok);
  CHECK_FALSE(bad.abnormal);
  CHECK(bad.log.find("undeclared") != std::string::npos);
  // The simulated crash (read by the worker): that build fails, the next one gets a new worker.
  setenv("GC2CL_FAULT_CL_BUILD", "crash:CRASH_HERE", 1);
  ClWorkerPool crashing(cl_worker_argv(), 1, 120);
  ClBuildOutcome crashed = crashing.build("kernel void k() { int CRASH_HERE = 0; }", "");
  unsetenv("GC2CL_FAULT_CL_BUILD");
  CHECK(crashed.abnormal);
  CHECK(crashed.log.rfind("the OpenCL compiler crashed (signal 11", 0) == 0);
  CHECK(crashing.build("kernel void k(global float* x) { x[0] = 2.0f; }", "").ok);
}
