// The CUDA memory API on a real OpenCL device: every copy kind, offsets, memset, symbols, the
// error paths, device selection calls, reset.
#include <catch2/catch.hpp>

#include <dirent.h>
#include <sched.h>

#include <CL/cl.h>

#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "opencl_helper.h"
#include "test_env.h"

TEST_CASE("runtime initialises lazily and reports what it chose", "[cl][runtime]") {
  ScopedEnv env({});
  gc2cl::RuntimeInfo info;
  REQUIRE(gc2cl::runtime_info(&info) == cudaSuccess);
  CHECK_FALSE(info.platform_name.empty());
  CHECK_FALSE(info.device_name.empty());
  CHECK(info.clusters == 1);
  CHECK(info.wait == gc2cl::WaitStrategy::block);
  CHECK(info.build_options.find("-cl-std=CL1.2") == 0);
  CHECK(info.build_options.find("-DGC2CL_CLUSTERS=1") != std::string::npos);
  int count = 0;
  REQUIRE(cudaGetDeviceCount(&count) == cudaSuccess);
  CHECK(count >= 1);
  int device = -1;
  REQUIRE(cudaGetDevice(&device) == cudaSuccess);
  CHECK(device == 0);
  CHECK(cudaSetDevice(0) == cudaSuccess);
  CHECK(cudaSetDevice(count) == cudaErrorNotSupported);  // already initialised on device 0
  CHECK(cudaGetLastError() == cudaErrorNotSupported);
  CHECK(cudaGetLastError() == cudaSuccess);
}

namespace {
// The CPUs each thread of this process may run on, for the threads bound to exactly one CPU.
std::set<int> single_cpu_threads() {
  std::set<int> cpus;
  DIR* dir = opendir("/proc/self/task");
  if (!dir) return cpus;
  while (dirent* entry = readdir(dir)) {
    const int tid = std::atoi(entry->d_name);
    cpu_set_t set;
    CPU_ZERO(&set);
    if (tid <= 0 || sched_getaffinity(tid, sizeof set, &set) != 0 || CPU_COUNT(&set) != 1) continue;
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
      if (CPU_ISSET(cpu, &set)) cpus.insert(cpu);
  }
  closedir(dir);
  return cpus;
}

cl_uint first_device_compute_units() {
  cl_platform_id platform = nullptr;
  cl_device_id device = nullptr;
  cl_uint units = 0;
  if (clGetPlatformIDs(1, &platform, nullptr) == CL_SUCCESS &&
      clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 1, &device, nullptr) == CL_SUCCESS)
    clGetDeviceInfo(device, CL_DEVICE_MAX_COMPUTE_UNITS, sizeof units, &units, nullptr);
  return units;
}
}  // namespace

TEST_CASE("PoCL's CPU workers run pinned, worker i on CPU i", "[cl][runtime][pinning]") {
  ScopedEnv env({});
  gc2cl::RuntimeInfo info;
  REQUIRE(gc2cl::runtime_info(&info) == cudaSuccess);
  INFO("platform " << info.platform_name << ", pinning: " << info.pinning);
  if (info.platform_name.find("Portable Computing Language") == std::string::npos) {
    CHECK_FALSE(info.pinning.empty());
    return;  // POCL_AFFINITY means nothing to another implementation
  }
  cpu_set_t mask;
  CPU_ZERO(&mask);
  REQUIRE(sched_getaffinity(0, sizeof mask, &mask) == 0);
  const cl_uint workers = first_device_compute_units();
  REQUIRE(workers >= 1);
  // The process may use exactly CPUs 0 .. workers-1.
  bool mask_is_workers_cpus = CPU_COUNT(&mask) == static_cast<int>(workers);
  for (cl_uint cpu = 0; cpu < workers; ++cpu) mask_is_workers_cpus = mask_is_workers_cpus && CPU_ISSET(cpu, &mask);
  // The user's choice, passed through.
  if (info.pinning.rfind("POCL_AFFINITY=", 0) == 0 || info.pinning == "GC2CL_PIN_WORKERS=0") return;
  // Otherwise the runtime decided: pinned exactly where pinning confines no worker further.
  REQUIRE(info.workers_pinned == mask_is_workers_cpus);
  if (!info.workers_pinned) return;
  // PoCL honoured it: each worker's thread is bound to its own CPU.
  const std::set<int> bound = single_cpu_threads();
  for (cl_uint cpu = 0; cpu < workers; ++cpu) CHECK(bound.count(static_cast<int>(cpu)) == 1);
}

TEST_CASE("cudaMalloc of pointer-to-array types, all copy kinds, offsets", "[cl][memory]") {
  ScopedEnv env({});
  double (*gpu_x)[1000];
  double (*gpu_y)[1000];
  REQUIRE(cudaMalloc(&gpu_x, 8000ULL) == cudaSuccess);
  REQUIRE(cudaMalloc(&gpu_y, sizeof(double[1000])) == cudaSuccess);
  CHECK(gc2cl::is_device_pointer(*gpu_x));
  CHECK(gc2cl::is_device_pointer(&(*gpu_x)[999]));
  CHECK_FALSE(gc2cl::is_device_pointer(&(*gpu_x)[1000]));
  std::vector<double> x(1000);
  for (int i = 0; i < 1000; ++i) x[i] = i * 0.5;
  REQUIRE(cudaMemcpy(*gpu_x, &x[0], sizeof(double[1000]), cudaMemcpyHostToDevice) == cudaSuccess);
  // D2D with offsets on both sides: y[100..199] = x[500..599]
  REQUIRE(cudaMemcpy(&(*gpu_y)[100], &(*gpu_x)[500], 100 * sizeof(double), cudaMemcpyDeviceToDevice) == cudaSuccess);
  REQUIRE(cudaMemset(*gpu_y, 0, 100 * sizeof(double)) == cudaSuccess);
  REQUIRE(cudaMemset(&(*gpu_y)[200], 0xFF, 800 * sizeof(double)) == cudaSuccess);
  std::vector<double> y(1000, -1.0);
  REQUIRE(cudaMemcpy(&y[0], *gpu_y, sizeof(double[1000]), cudaMemcpyDeviceToHost) == cudaSuccess);
  for (int i = 0; i < 100; ++i) REQUIRE(y[i] == 0.0);
  for (int i = 100; i < 200; ++i) REQUIRE(y[i] == (i + 400) * 0.5);
  unsigned char ff[sizeof(double)];
  std::memcpy(ff, &y[500], sizeof ff);
  for (unsigned char c : ff) CHECK(c == 0xFF);
  // H2D into the middle, D2H from the middle, Default direction
  const double seven = 7.0;
  REQUIRE(cudaMemcpy(*gpu_x + 10, &seven, sizeof seven, cudaMemcpyHostToDevice) == cudaSuccess);
  double back = 0.0;
  REQUIRE(cudaMemcpy(&back, &(*gpu_x)[10], sizeof back, cudaMemcpyDefault) == cudaSuccess);
  CHECK(back == 7.0);
  REQUIRE(cudaMemcpy(&back, &x[4], sizeof back, cudaMemcpyHostToHost) == cudaSuccess);
  CHECK(back == 2.0);
  // a large copy (past the staging limit) goes through unstaged
  std::vector<double> big(100000, 3.0), big_back(100000);
  double* gpu_big = nullptr;
  REQUIRE(cudaMalloc(&gpu_big, big.size() * sizeof(double)) == cudaSuccess);
  REQUIRE(cudaMemcpy(gpu_big, big.data(), big.size() * sizeof(double), cudaMemcpyHostToDevice) == cudaSuccess);
  REQUIRE(cudaMemcpy(big_back.data(), gpu_big, big.size() * sizeof(double), cudaMemcpyDeviceToHost) == cudaSuccess);
  CHECK(big_back == big);
  // staged copies: the host buffer may be reused at once
  std::vector<double> staged(64);
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 64; ++i) staged[i] = round * 100 + i;
    REQUIRE(cudaMemcpy(*gpu_x + 64 * round, staged.data(), 64 * sizeof(double), cudaMemcpyHostToDevice) == cudaSuccess);
    std::fill(staged.begin(), staged.end(), -5.0);
  }
  REQUIRE(cudaMemcpy(&x[0], *gpu_x, 192 * sizeof(double), cudaMemcpyDeviceToHost) == cudaSuccess);
  for (int i = 0; i < 192; ++i) REQUIRE(x[i] == (i / 64) * 100 + i % 64);
  CHECK(cudaFree(*gpu_x) == cudaSuccess);
  CHECK(cudaFree(*gpu_y) == cudaSuccess);
  CHECK(cudaFree(gpu_big) == cudaSuccess);
  CHECK(cudaDeviceSynchronize() == cudaSuccess);
  CHECK(cudaGetLastError() == cudaSuccess);
}

TEST_CASE("memory misuse returns CUDA error codes", "[cl][memory][errors]") {
  ScopedEnv env({});
  char* gpu = nullptr;
  REQUIRE(cudaMalloc(&gpu, 64) == cudaSuccess);
  char host[128] = {};
  CHECK(cudaMemcpy(gpu, host, 65, cudaMemcpyHostToDevice) == cudaErrorInvalidValue);
  CHECK(std::string(gc2cl::last_error_detail()).find("runs past the end") != std::string::npos);
  CHECK(cudaMemcpy(host, gpu + 32, 33, cudaMemcpyDeviceToHost) == cudaErrorInvalidValue);
  CHECK(cudaMemcpy(host, host + 64, 8, cudaMemcpyDeviceToHost) == cudaErrorInvalidDevicePointer);
  CHECK(cudaMemcpy(gpu, gpu, 8, cudaMemcpyHostToDevice) == cudaErrorInvalidValue);  // never dereferenced
  CHECK(cudaMemcpy(gpu, host, 8, static_cast<cudaMemcpyKind>(9)) == cudaErrorInvalidMemcpyDirection);
  CHECK(cudaMemset(gpu + 60, 1, 8) == cudaErrorInvalidValue);
  CHECK(cudaPeekAtLastError() == cudaErrorInvalidValue);
  CHECK(cudaGetLastError() == cudaErrorInvalidValue);
  CHECK(cudaGetLastError() == cudaSuccess);
  CHECK(cudaFree(gpu + 1) == cudaErrorInvalidDevicePointer);
  CHECK(cudaFree(gpu) == cudaSuccess);
  CHECK(cudaFree(gpu) == cudaErrorInvalidDevicePointer);
  CHECK(cudaFree(host) == cudaErrorInvalidDevicePointer);
  CHECK(cudaFree(nullptr) == cudaSuccess);
  CHECK(cudaMemcpy(host, gpu, 8, cudaMemcpyDeviceToHost) == cudaErrorInvalidDevicePointer);
  CHECK(std::string(cudaGetErrorName(cudaGetLastError())) == "cudaErrorInvalidDevicePointer");
  void* huge = nullptr;
  CHECK(cudaMalloc(&huge, size_t(1) << 62) == cudaErrorMemoryAllocation);
  CHECK(huge == nullptr);
  CHECK(cudaMalloc(static_cast<void**>(nullptr), 8) == cudaErrorInvalidValue);
  cudaGetLastError();
}

TEST_CASE("symbols: named device buffers", "[cl][memory][symbols]") {
  ScopedEnv env({});
  const float table[4] = {1.5f, 2.5f, 3.5f, 4.5f};
  REQUIRE(cudaMemcpyToSymbol("lookup_table", table, sizeof table, 0ULL, cudaMemcpyHostToDevice) == cudaSuccess);
  float out[4] = {};
  REQUIRE(cudaMemcpyFromSymbol(out, "lookup_table", sizeof out) == cudaSuccess);
  CHECK(std::memcmp(out, table, sizeof out) == 0);
  CHECK(cudaMemcpyFromSymbol(out, "nope", 4) == cudaErrorInvalidSymbol);
  CHECK(cudaMemcpyToSymbol("lookup_table", table, sizeof table, 4) == cudaErrorInvalidValue);
  void* p = gc2cl::symbol_address("lookup_table", sizeof table);
  REQUIRE(p != nullptr);
  CHECK(gc2cl::is_device_pointer(p));
  cudaGetLastError();
}

TEST_CASE("cudaDeviceReset frees everything and forgets old pointers", "[cl][runtime]") {
  ScopedEnv env({});
  void* p = nullptr;
  REQUIRE(cudaMalloc(&p, 128) == cudaSuccess);
  REQUIRE(cudaDeviceReset() == cudaSuccess);
  CHECK(cudaFree(p) == cudaErrorInvalidDevicePointer);
  void* q = nullptr;
  REQUIRE(cudaMalloc(&q, 128) == cudaSuccess);
  CHECK(q != p);  // addresses are never handed out twice
  CHECK(cudaFree(q) == cudaSuccess);
  cudaGetLastError();
}

TEST_CASE("invalid environment switches fail initialisation with a clear detail", "[cl][runtime]") {
  ScopedEnv env({{"GC2CL_WAIT", "sleep"}});
  void* p = nullptr;
  CHECK(cudaMalloc(&p, 8) == cudaErrorInitializationError);
  CHECK(std::string(gc2cl::last_error_detail()) ==
        "cudaErrorInitializationError: GC2CL_WAIT='sleep' is invalid (expected block or poll)");
  CHECK(cudaMalloc(&p, 8) == cudaErrorInitializationError);  // sticky until a reset
  cudaGetLastError();
}

TEST_CASE("a platform that does not exist is reported", "[cl][runtime]") {
  ScopedEnv env({{"GC2CL_PLATFORM", "NoSuchPlatformName"}});
  CHECK(gc2cl::initialize() == cudaErrorInvalidDevice);
  CHECK(std::string(gc2cl::last_error_detail()).find("matches no platform") != std::string::npos);
  cudaGetLastError();
}
