// FFT library comparison on the OpenCL device (not a test): clFFT against VkFFT's OpenCL backend,
// n batched in-place double-complex transforms of length n, n = 64, 128, 256, on one raw OpenCL
// queue (no gc2cl runtime). Both results are checked against each other before timing. Each
// repetition runs both, alternating which goes first; medians side by side. This is the measurement
// behind the choice of clFFT for gc2cl::fft (docs/performance.md, "Library calls").
//   gc2cl_fft_compare_bench [repetitions]   (default 7)
#define VKFFT_BACKEND 3
#include <CL/cl.h>
#include <clFFT.h>
#include <vkFFT.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

namespace {
using Clock = std::chrono::steady_clock;
double ms(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  cl_platform_id platform;
  cl_device_id device;
  cl_uint count = 0;
  if (clGetPlatformIDs(1, &platform, &count) != CL_SUCCESS || count == 0 ||
      clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 1, &device, nullptr) != CL_SUCCESS) {
    std::fprintf(stderr, "no OpenCL device\n");
    return 77;
  }
  cl_int err = CL_SUCCESS;
  cl_context context = clCreateContext(nullptr, 1, &device, nullptr, nullptr, &err);
  cl_command_queue queue = clCreateCommandQueue(context, device, 0, &err);
  clfftSetupData setup;
  clfftInitSetupData(&setup);
  clfftSetup(&setup);
  std::printf("median of %d runs each, alternating order; Z2Z, n transforms of length n, in place\n", reps);
  for (size_t n : {64, 128, 256}) {
    const size_t elems = n * n, bytes = elems * sizeof(std::complex<double>);
    std::vector<std::complex<double>> host(elems), a(elems), b(elems);
    for (size_t i = 0; i < elems; ++i) host[i] = {std::cos(0.01 * i), std::sin(0.03 * i)};
    cl_mem buf_cl = clCreateBuffer(context, CL_MEM_READ_WRITE, bytes, nullptr, &err);
    cl_mem buf_vk = clCreateBuffer(context, CL_MEM_READ_WRITE, bytes, nullptr, &err);

    clfftPlanHandle plan;
    size_t len = n;
    clfftCreateDefaultPlan(&plan, context, CLFFT_1D, &len);
    clfftSetPlanPrecision(plan, CLFFT_DOUBLE);
    clfftSetLayout(plan, CLFFT_COMPLEX_INTERLEAVED, CLFFT_COMPLEX_INTERLEAVED);
    clfftSetResultLocation(plan, CLFFT_INPLACE);
    clfftSetPlanBatchSize(plan, n);
    clfftSetPlanDistance(plan, n, n);
    const double bake_cl = ms([&] { clfftBakePlan(plan, 1, &queue, nullptr, nullptr); });

    VkFFTConfiguration config = {};
    VkFFTApplication app = {};
    uint64_t buffer_size = bytes;
    config.FFTdim = 1;
    config.size[0] = n;
    config.numberBatches = n;
    config.doublePrecision = 1;
    config.device = &device;
    config.context = &context;
    config.platform = &platform;
    config.buffer = &buf_vk;
    config.bufferSize = &buffer_size;
    VkFFTResult vr = VKFFT_SUCCESS;
    const double bake_vk = ms([&] { vr = initializeVkFFT(&app, config); });
    if (vr != VKFFT_SUCCESS) {
      std::fprintf(stderr, "VkFFT initialisation failed (%d) at n = %zu\n", static_cast<int>(vr), n);
      return 1;
    }
    VkFFTLaunchParams launch = {};
    launch.commandQueue = &queue;
    launch.buffer = &buf_vk;

    auto run_cl = [&] {
      clfftEnqueueTransform(plan, CLFFT_FORWARD, 1, &queue, 0, nullptr, nullptr, &buf_cl, nullptr, nullptr);
      clFinish(queue);
    };
    auto run_vk = [&] {
      VkFFTAppend(&app, -1, &launch);
      clFinish(queue);
    };
    // Same input, one transform each, results compared.
    clEnqueueWriteBuffer(queue, buf_cl, CL_TRUE, 0, bytes, host.data(), 0, nullptr, nullptr);
    clEnqueueWriteBuffer(queue, buf_vk, CL_TRUE, 0, bytes, host.data(), 0, nullptr, nullptr);
    run_cl();
    run_vk();
    clEnqueueReadBuffer(queue, buf_cl, CL_TRUE, 0, bytes, a.data(), 0, nullptr, nullptr);
    clEnqueueReadBuffer(queue, buf_vk, CL_TRUE, 0, bytes, b.data(), 0, nullptr, nullptr);
    double diff = 0, scale = 0;
    for (size_t i = 0; i < elems; ++i) diff = std::max(diff, std::abs(a[i] - b[i])), scale = std::max(scale, std::abs(a[i]));
    std::vector<double> tc, tv;
    for (int r = 0; r < reps; ++r) {
      if (r % 2 == 0) {
        tc.push_back(ms(run_cl));
        tv.push_back(ms(run_vk));
      } else {
        tv.push_back(ms(run_vk));
        tc.push_back(ms(run_cl));
      }
    }
    std::printf("n=%-4zu clFFT %8.3f ms  VkFFT %8.3f ms  VkFFT/clFFT %5.2f | plan: clFFT %7.1f ms, VkFFT %7.1f ms | "
                "results differ by %.2g (relative)\n",
                n, median(tc), median(tv), median(tv) / median(tc), bake_cl, bake_vk, diff / scale);
    deleteVkFFT(&app);
    clfftDestroyPlan(&plan);
    clReleaseMemObject(buf_cl);
    clReleaseMemObject(buf_vk);
  }
  clfftTeardown();
  clReleaseCommandQueue(queue);
  clReleaseContext(context);
  return 0;
}
