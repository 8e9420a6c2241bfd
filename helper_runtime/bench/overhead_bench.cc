// Overhead benchmark: the helper runtime's launch + copy path against the same raw OpenCL calls on
// the same device, interleaved (helper, raw, helper, raw, ...) so drift affects both alike; prints
// the median of each and the ratio. Not a test.
//   gc2cl_runtime_overhead_bench [repetitions=2000] [elements=256] [launches_per_sync=50] [aa|rawfirst]
// Environment switches of the runtime apply to the helper side (GC2CL_WAIT=poll, ...). With "aa"
// the helper side is replaced by a second raw context: the A/A ratio shows the bench's own bias
// (PoCL runs a context created later slightly faster); "rawfirst" creates the raw context before the
// helper's, reversing that bias. Report both orders.
#include <CL/cl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "opencl_helper.h"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

#define CHECK_CL(call)                                                              \
  do {                                                                              \
    const cl_int e_ = (call);                                                       \
    if (e_ != CL_SUCCESS) {                                                         \
      std::fprintf(stderr, "%s:%d: %s failed: %d\n", __FILE__, __LINE__, #call, e_); \
      std::exit(1);                                                                 \
    }                                                                               \
  } while (0)

// The raw OpenCL side: what a hand port writes for the same work, on the same device.
struct Raw {
  cl_context context = nullptr;
  cl_command_queue queue = nullptr;
  cl_program program = nullptr;
  cl_kernel kernel = nullptr;
  cl_mem x = nullptr, y = nullptr;

  void init(size_t bytes) {
    cl_platform_id platform;
    CHECK_CL(clGetPlatformIDs(1, &platform, nullptr));
    cl_device_id device;
    CHECK_CL(clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 1, &device, nullptr));
    cl_int err;
    context = clCreateContext(nullptr, 1, &device, nullptr, nullptr, &err);
    CHECK_CL(err);
    queue = clCreateCommandQueue(context, device, 0, &err);
    CHECK_CL(err);
    std::ifstream f(std::string(GC2CL_BENCH_KERNEL_DIR) + "/bench_kernels.cl");
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string src = ss.str();
    const char* text = src.c_str();
    program = clCreateProgramWithSource(context, 1, &text, nullptr, &err);
    CHECK_CL(err);
    const std::string options = std::string("-cl-std=CL1.2 -I") + GC2CL_DEVICE_DIR;
    CHECK_CL(clBuildProgram(program, 1, &device, options.c_str(), nullptr, nullptr));
    kernel = clCreateKernel(program, "axpy", &err);
    CHECK_CL(err);
    x = clCreateBuffer(context, CL_MEM_READ_WRITE, bytes, nullptr, &err);
    CHECK_CL(err);
    y = clCreateBuffer(context, CL_MEM_READ_WRITE, bytes, nullptr, &err);
    CHECK_CL(err);
  }
  void set_args(double a, int n) {
    CHECK_CL(clSetKernelArg(kernel, 0, sizeof(cl_mem), &y));
    CHECK_CL(clSetKernelArg(kernel, 1, sizeof(cl_mem), &x));
    CHECK_CL(clSetKernelArg(kernel, 2, sizeof a, &a));
    CHECK_CL(clSetKernelArg(kernel, 3, sizeof n, &n));
  }
  void launch(size_t global, size_t local) {
    CHECK_CL(clEnqueueNDRangeKernel(queue, kernel, 1, nullptr, &global, &local, 0, nullptr, nullptr));
  }
  ~Raw() {
    if (!context) return;
    clReleaseMemObject(x);
    clReleaseMemObject(y);
    clReleaseKernel(kernel);
    clReleaseProgram(program);
    clReleaseCommandQueue(queue);
    clReleaseContext(context);
  }
};

const gc2cl::ProgramRef k_program{"bench_kernels.cl", nullptr};

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 2000;
  const int n = argc > 2 ? std::atoi(argv[2]) : 256;
  const int burst = argc > 3 ? std::atoi(argv[3]) : 50;
  const bool aa = argc > 4 && std::string(argv[4]) == "aa";
  const bool raw_first = argc > 4 && std::string(argv[4]) == "rawfirst";
  const size_t bytes = static_cast<size_t>(n) * sizeof(double);
  const unsigned block = 128U;
  const unsigned grid = static_cast<unsigned>((n + block - 1) / block);
  gc2cl::add_kernel_search_dir(GC2CL_BENCH_KERNEL_DIR);
  Raw raw, raw_b;
  if (raw_first) raw.init(bytes);
  if (gc2cl::initialize() != cudaSuccess) {
    std::fprintf(stderr, "no OpenCL device: %s\n", gc2cl::last_error_detail());
    return 77;
  }
  gc2cl::RuntimeInfo info;
  gc2cl::runtime_info(&info);

  std::vector<double> hx(n), hy(n);
  for (int i = 0; i < n; ++i) hx[i] = i;
  double* gx = nullptr;
  double* gy = nullptr;
  cudaMalloc(&gx, bytes);
  cudaMalloc(&gy, bytes);
  cudaMemset(gy, 0, bytes);
  if (!raw_first) raw.init(bytes);
  CHECK_CL(clEnqueueWriteBuffer(raw.queue, raw.y, CL_TRUE, 0, bytes, hy.data(), 0, nullptr, nullptr));
  if (aa) {
    raw_b.init(bytes);
    CHECK_CL(clEnqueueWriteBuffer(raw_b.queue, raw_b.y, CL_TRUE, 0, bytes, hy.data(), 0, nullptr, nullptr));
  }

  auto raw_b_cycle = [&] {
    CHECK_CL(clEnqueueWriteBuffer(raw_b.queue, raw_b.x, CL_FALSE, 0, bytes, hx.data(), 0, nullptr, nullptr));
    raw_b.set_args(0.5, n);
    raw_b.launch(static_cast<size_t>(grid) * block, block);
    CHECK_CL(clEnqueueReadBuffer(raw_b.queue, raw_b.y, CL_TRUE, 0, bytes, hy.data(), 0, nullptr, nullptr));
  };
  auto raw_b_burst = [&] {
    for (int k = 0; k < burst; ++k) {
      raw_b.set_args(0.5, n);
      raw_b.launch(static_cast<size_t>(grid) * block, block);
    }
    CHECK_CL(clFinish(raw_b.queue));
  };
  auto helper_cycle_impl = [&] {
    cudaMemcpy(gx, hx.data(), bytes, cudaMemcpyHostToDevice);
    gc2cl::launch(k_program, "axpy", dim3(grid), dim3(block),
                  {gc2cl::global_arg(gy), gc2cl::global_arg(gx), gc2cl::scalar_arg<double>(0.5),
                   gc2cl::scalar_arg<int>(n)});
    cudaMemcpy(hy.data(), gy, bytes, cudaMemcpyDeviceToHost);
  };
  auto raw_cycle = [&] {
    CHECK_CL(clEnqueueWriteBuffer(raw.queue, raw.x, CL_FALSE, 0, bytes, hx.data(), 0, nullptr, nullptr));
    raw.set_args(0.5, n);
    raw.launch(static_cast<size_t>(grid) * block, block);
    CHECK_CL(clEnqueueReadBuffer(raw.queue, raw.y, CL_TRUE, 0, bytes, hy.data(), 0, nullptr, nullptr));
  };
  auto helper_burst_impl = [&] {
    for (int k = 0; k < burst; ++k) {
      gc2cl::launch(k_program, "axpy", dim3(grid), dim3(block),
                    {gc2cl::global_arg(gy), gc2cl::global_arg(gx), gc2cl::scalar_arg<double>(0.5),
                     gc2cl::scalar_arg<int>(n)});
    }
    cudaDeviceSynchronize();
  };
  auto raw_burst = [&] {
    for (int k = 0; k < burst; ++k) {
      raw.set_args(0.5, n);
      raw.launch(static_cast<size_t>(grid) * block, block);
    }
    CHECK_CL(clFinish(raw.queue));
  };
  auto helper_cycle = [&] { aa ? raw_b_cycle() : helper_cycle_impl(); };
  auto helper_burst = [&] { aa ? raw_b_burst() : helper_burst_impl(); };
  auto time_us = [](auto&& f) {
    const auto t0 = Clock::now();
    f();
    return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  };

  // warm-up: program builds, first-touch allocations
  for (int i = 0; i < 20; ++i) {
    helper_cycle();
    raw_cycle();
  }
  std::vector<double> h_cycle, r_cycle, h_burst, r_burst;
  for (int i = 0; i < reps; ++i) {
    if (i % 2 == 0) {  // alternate which goes first, so neither always runs on a warmer cache
      h_cycle.push_back(time_us(helper_cycle));
      r_cycle.push_back(time_us(raw_cycle));
    } else {
      r_cycle.push_back(time_us(raw_cycle));
      h_cycle.push_back(time_us(helper_cycle));
    }
  }
  for (int i = 0; i < std::max(1, reps / 10); ++i) {
    if (i % 2 == 0) {
      h_burst.push_back(time_us(helper_burst) / burst);
      r_burst.push_back(time_us(raw_burst) / burst);
    } else {
      r_burst.push_back(time_us(raw_burst) / burst);
      h_burst.push_back(time_us(helper_burst) / burst);
    }
  }
  if (cudaGetLastError() != cudaSuccess) {
    std::fprintf(stderr, "helper error: %s\n", gc2cl::last_error_detail());
    return 1;
  }
  const double hc = median(h_cycle), rc = median(r_cycle), hb = median(h_burst), rb = median(r_burst);
  std::printf("device: %s (%s), wait=%s%s\n", info.device_name.c_str(), info.platform_name.c_str(),
              info.wait == gc2cl::WaitStrategy::poll ? "poll" : "block",
              aa ? "  [A/A: raw context vs a second raw context]" : raw_first ? "  [raw context created first]" : "");
  std::printf("cycle = H2D %zu B + launch + D2H %zu B, %d interleaved repetitions\n", bytes, bytes, reps);
  std::printf("  %-28s %10s %10s %8s\n", "", "helper us", "raw us", "ratio");
  std::printf("  %-28s %10.2f %10.2f %8.3f\n", "cycle (median)", hc, rc, hc / rc);
  std::printf("  %-28s %10.2f %10.2f %8.3f\n", "per launch, bursts of N", hb, rb, hb / rb);
  std::printf("  (bursts: %d launches then one sync, %zu bursts)\n", burst, h_burst.size());
  cudaFree(gx);
  cudaFree(gy);
  return 0;
}
