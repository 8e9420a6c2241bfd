// Streams and events on the runtime's one in-order queue: handles, stream-ordered async copies,
// recorded time points, and CUDA's error codes for misuse.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>
#include <vector>

#include "opencl_helper.h"
#include "test_env.h"

TEST_CASE("streams order async copies like the default stream", "[cl][streams]") {
  ScopedEnv env({});
  cudaStream_t s = nullptr;
  REQUIRE(cudaStreamCreateWithFlags(&s, cudaStreamNonBlocking) == cudaSuccess);
  REQUIRE(s != nullptr);
  std::vector<int> in(1000), out(1000, -1);
  for (int i = 0; i < 1000; ++i) in[static_cast<std::size_t>(i)] = 3 * i - 7;
  void* d = nullptr;
  REQUIRE(cudaMalloc(&d, 4000) == cudaSuccess);
  REQUIRE(cudaMemsetAsync(d, 0, 4000, s) == cudaSuccess);
  REQUIRE(cudaMemcpyAsync(d, in.data(), 4000, cudaMemcpyHostToDevice, s) == cudaSuccess);
  REQUIRE(cudaMemcpyAsync(out.data(), d, 4000, cudaMemcpyDeviceToHost, s) == cudaSuccess);
  REQUIRE(cudaStreamSynchronize(s) == cudaSuccess);
  CHECK(out == in);
  CHECK(cudaStreamQuery(s) == cudaSuccess);
  CHECK(cudaStreamDestroy(s) == cudaSuccess);
  CHECK(cudaStreamDestroy(nullptr) == cudaErrorInvalidResourceHandle);
  CHECK(cudaGetLastError() == cudaErrorInvalidResourceHandle);
  CHECK(cudaFree(d) == cudaSuccess);
}

TEST_CASE("events are completion points; elapsed time between two of them", "[cl][events]") {
  ScopedEnv env({});
  cudaEvent_t start = nullptr, stop = nullptr, untimed = nullptr;
  REQUIRE(cudaEventCreate(&start) == cudaSuccess);
  REQUIRE(cudaEventCreate(&stop) == cudaSuccess);
  REQUIRE(cudaEventCreateWithFlags(&untimed, cudaEventDisableTiming) == cudaSuccess);
  float ms = -1.0F;
  CHECK(cudaEventElapsedTime(&ms, start, stop) == cudaErrorNotReady);  // neither recorded
  REQUIRE(cudaEventRecord(start, nullptr) == cudaSuccess);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE(cudaEventRecord(stop) == cudaSuccess);
  REQUIRE(cudaEventSynchronize(stop) == cudaSuccess);
  CHECK(cudaEventQuery(stop) == cudaSuccess);
  REQUIRE(cudaEventElapsedTime(&ms, start, stop) == cudaSuccess);
  CHECK(ms >= 19.0F);  // at least the sleep between the two records
  REQUIRE(cudaEventRecord(untimed) == cudaSuccess);
  CHECK(cudaEventElapsedTime(&ms, start, untimed) == cudaErrorInvalidResourceHandle);
  CHECK(cudaEventElapsedTime(nullptr, start, stop) == cudaErrorInvalidValue);
  CHECK(cudaEventRecord(nullptr) == cudaErrorInvalidResourceHandle);
  cudaGetLastError();
  CHECK(cudaEventDestroy(start) == cudaSuccess);
  CHECK(cudaEventDestroy(stop) == cudaSuccess);
  CHECK(cudaEventDestroy(untimed) == cudaSuccess);
}
