// Runtime modes chosen by environment: sub-devices (GC2CL_CLUSTERS), wait strategies
// (GC2CL_WAIT), program binaries (save, GC2CL_PROGRAM_BINARY, GC2CL_SAVE_BINARY), profiling.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>
#include <thread>

#include <sys/stat.h>

#include <cstdio>
#include <string>
#include <vector>

#include "opencl_helper.h"
#include "test_env.h"
#include "test_kernel_types.h"

namespace {

// A device that cannot be split: a warning where that is this machine's limit (one core), a
// failure where CI requires the device (GC2CL_REQUIRE_DEVICE=1 and two or more cores, as PoCL's
// CPU device then splits).
void split_unavailable() {
  const char* required = std::getenv("GC2CL_REQUIRE_DEVICE");
  if (required != nullptr && std::string(required) == "1" && std::thread::hardware_concurrency() >= 2) {
    FAIL("device cannot be split into 2 sub-devices: " << gc2cl::last_error_detail());
  }
  WARN("device cannot be split into 2 sub-devices: " << gc2cl::last_error_detail());
}

}  // namespace

namespace {

// A workload touching every launch feature; returns all results concatenated as doubles.
std::vector<double> workload() {
  std::vector<double> out;
  const int n = 3000;
  std::vector<double> a(n), b(n), c(n);
  for (int i = 0; i < n; ++i) {
    a[i] = i * 0.25;
    b[i] = 1.0 / (i + 1);
  }
  double *ga, *gb, *gc;
  cudaMalloc(&ga, n * sizeof(double));
  cudaMalloc(&gb, n * sizeof(double));
  cudaMalloc(&gc, n * sizeof(double));
  cudaMemcpy(ga, a.data(), n * sizeof(double), cudaMemcpyHostToDevice);
  cudaMemcpy(gb, b.data(), n * sizeof(double), cudaMemcpyHostToDevice);
  // one work-item per element, odd block count (padded under clusters)
  gc2cl::launch(k_test_program, "scale", dim3(47U), dim3(64U),
                {gc2cl::global_arg(ga), gc2cl::scalar_arg<double>(1.5), gc2cl::scalar_arg<int>(n)});
  // grid-stride, small grid
  gc2cl::launch(k_test_program, "grid_stride_add", dim3(3U), dim3(128U),
                {gc2cl::global_arg(ga), gc2cl::global_arg(gb), gc2cl::global_arg(gc), gc2cl::scalar_arg<int>(n)});
  // packed + offset (16 doubles = 128 bytes)
  packed_axpy_args args{};
  args.a = 2.0;
  args.n = n - 16;
  args.flag = 1;
  gc2cl::launch(k_test_program, "packed_axpy", dim3(12U), dim3(256U),
                {gc2cl::global_arg(ga + 16), gc2cl::packed_arg(&args, sizeof args), gc2cl::global_arg(gc)});
  // a 1-block scalar kernel
  uint64_t* counter = nullptr;
  cudaMalloc(&counter, sizeof(uint64_t));
  cudaMemset(counter, 0, sizeof(uint64_t));
  gc2cl::launch(k_test_program, "count", dim3(1U), dim3(32U),
                {gc2cl::global_arg(counter), gc2cl::scalar_arg<int>(1)});
  gc2cl::launch(k_test_program, "count", dim3(5U), dim3(32U),
                {gc2cl::global_arg(counter), gc2cl::scalar_arg<int>(150)});
  cudaMemcpy(c.data(), gc, n * sizeof(double), cudaMemcpyDeviceToHost);
  out.insert(out.end(), c.begin(), c.end());
  uint64_t count = 0;
  cudaMemcpy(&count, counter, sizeof count, cudaMemcpyDeviceToHost);
  out.push_back(static_cast<double>(count));
  // the index helpers over a 2-D grid
  const dim3 grid(4U, 2U), block(4U, 2U);
  const int total = 64;
  uint64_t *gidx, *gtotal;
  int *gblock, *gthread, *gper, *gblocks;
  unsigned char* glast;
  cudaMalloc(&gidx, total * 8);
  cudaMalloc(&gtotal, total * 8);
  cudaMalloc(&gblock, total * 4);
  cudaMalloc(&gthread, total * 4);
  cudaMalloc(&gper, total * 4);
  cudaMalloc(&gblocks, total * 4);
  cudaMalloc(&glast, total);
  gc2cl::launch(k_test_program, "ids", grid, block,
                {gc2cl::global_arg(gidx), gc2cl::global_arg(gblock), gc2cl::global_arg(gthread),
                 gc2cl::global_arg(gtotal), gc2cl::global_arg(gper), gc2cl::global_arg(gblocks),
                 gc2cl::global_arg(glast)});
  std::vector<uint64_t> u(total);
  std::vector<int> s(total);
  std::vector<unsigned char> l(total);
  for (uint64_t* p : {gidx, gtotal}) {
    cudaMemcpy(u.data(), p, total * 8, cudaMemcpyDeviceToHost);
    for (uint64_t v : u) out.push_back(static_cast<double>(v));
  }
  for (int* p : {gblock, gthread, gper, gblocks}) {
    cudaMemcpy(s.data(), p, total * 4, cudaMemcpyDeviceToHost);
    for (int v : s) out.push_back(v);
  }
  cudaMemcpy(l.data(), glast, total, cudaMemcpyDeviceToHost);
  for (unsigned char v : l) out.push_back(v);
  // 2-D
  int* g2 = nullptr;
  cudaMalloc(&g2, 45 * 20 * sizeof(int));
  gc2cl::launch(k_test_program, "index2d", dim3(3U, 3U), dim3(16U, 8U),
                {gc2cl::global_arg(g2), gc2cl::scalar_arg<int>(45), gc2cl::scalar_arg<int>(20)});
  std::vector<int> o2(45 * 20);
  cudaMemcpy(o2.data(), g2, o2.size() * sizeof(int), cudaMemcpyDeviceToHost);
  for (int v : o2) out.push_back(v);
  for (void* p : {static_cast<void*>(ga), static_cast<void*>(gb), static_cast<void*>(gc), static_cast<void*>(counter),
                  static_cast<void*>(gidx), static_cast<void*>(gtotal), static_cast<void*>(gblock),
                  static_cast<void*>(gthread), static_cast<void*>(gper), static_cast<void*>(gblocks),
                  static_cast<void*>(glast), static_cast<void*>(g2)})
    cudaFree(p);
  return out;
}

std::string scratch_dir() {
  const std::string dir = GC2CL_TEST_SCRATCH_DIR;
  mkdir(dir.c_str(), 0755);
  return dir;
}

}  // namespace

TEST_CASE("over sub-devices a kernel that observes only its global index runs in narrower work-groups",
          "[cl][clusters][narrow]") {
  const gc2cl::ProgramRef program{"global_index_only.cl", nullptr};
  const int n = 2000;
  for (const char* clusters : {"1", "2"}) {
    ScopedEnv env({{"GC2CL_CLUSTERS", clusters}});
    double* d = nullptr;
    REQUIRE(cudaMalloc(&d, n * sizeof(double)) == cudaSuccess);
    REQUIRE(cudaMemset(d, 0, n * sizeof(double)) == cudaSuccess);
    // 4 GPU-Coder-wide blocks of 512 (2,048 work-items for 2,000 elements).
    gc2cl::launch(program, "square_index", dim3(4U), dim3(512U),
                  {gc2cl::global_arg(d), gc2cl::scalar_arg<int>(n)});
    REQUIRE(cudaGetLastError() == cudaSuccess);
    std::vector<double> out(n, -1.0);
    REQUIRE(cudaMemcpy(out.data(), d, n * sizeof(double), cudaMemcpyDeviceToHost) == cudaSuccess);
    for (int i = 0; i < n; ++i) REQUIRE(out[i] == static_cast<double>(i) * i);
    const gc2cl::LaunchGeometry g = gc2cl::last_launch_geometry();
    CHECK(g.global[0] == 2048);
    // Whole device: the CUDA block. Two sub-devices: halved until 16 work-groups each (64 wide).
    CHECK(g.local[0] == (std::string(clusters) == "1" ? 512U : 64U));
    REQUIRE(cudaFree(d) == cudaSuccess);
  }
  // A program that can see its block structure keeps the CUDA block (test_kernels.cl has
  // mwGetThreadIndexWithinBlock, and includes a header of its own).
  ScopedEnv env({{"GC2CL_CLUSTERS", "2"}});
  double* x = nullptr;
  REQUIRE(cudaMalloc(&x, 1024 * sizeof(double)) == cudaSuccess);
  gc2cl::launch(k_test_program, "scale", dim3(2U), dim3(512U),
                {gc2cl::global_arg(x), gc2cl::scalar_arg<double>(2.0), gc2cl::scalar_arg<int>(1024)});
  REQUIRE(cudaDeviceSynchronize() == cudaSuccess);
  CHECK(gc2cl::last_launch_geometry().local[0] == 512U);
  REQUIRE(cudaFree(x) == cudaSuccess);
}

TEST_CASE("GC2CL_CLUSTERS=2 spreads launches over two sub-devices with identical results", "[cl][clusters]") {
  std::vector<double> one, two;
  {
    ScopedEnv env({{"GC2CL_CLUSTERS", "1"}});
    one = workload();
    REQUIRE(cudaGetLastError() == cudaSuccess);
  }
  {
    ScopedEnv env({{"GC2CL_CLUSTERS", "2"}});
    gc2cl::RuntimeInfo info;
    const cudaError_t e = gc2cl::runtime_info(&info);
    if (e == cudaErrorNotSupported) {
      split_unavailable();
      return;
    }
    REQUIRE(e == cudaSuccess);
    CHECK(info.clusters == 2);
    CHECK(info.build_options.find("-DGC2CL_CLUSTERS=2") != std::string::npos);
    two = workload();
    REQUIRE(cudaGetLastError() == cudaSuccess);
  }
  REQUIRE(one.size() == two.size());
  CHECK(one == two);
  CHECK(one[3000] == 151.0);  // count: 1 + 150 work-items
}

TEST_CASE("GC2CL_CLUSTERS=2 interleaves blocks over the sub-devices", "[cl][clusters]") {
  ScopedEnv env({{"GC2CL_CLUSTERS", "2"}});
  if (gc2cl::initialize() == cudaErrorNotSupported) {
    split_unavailable();
    return;
  }
  // Block b runs on sub-device b % 2, so costly neighbouring blocks (GPU Coder orders threads by
  // the loop nest) are shared rather than all on one sub-device. 7 blocks are not padded to 8:
  // every block sees gridDim.x = 7, only block 6 is the last, and no eighth block runs.
  const int slots = 8;
  int *chunk = nullptr, *grid = nullptr;
  REQUIRE(cudaMalloc(&chunk, slots * sizeof(int)) == cudaSuccess);
  REQUIRE(cudaMalloc(&grid, slots * sizeof(int)) == cudaSuccess);
  REQUIRE(cudaMemset(chunk, 0xff, slots * sizeof(int)) == cudaSuccess);
  REQUIRE(cudaMemset(grid, 0xff, slots * sizeof(int)) == cudaSuccess);
  gc2cl::launch(k_test_program, "placement", dim3(7U), dim3(16U), {gc2cl::global_arg(chunk), gc2cl::global_arg(grid)});
  std::vector<int> out(slots), seen(slots);
  REQUIRE(cudaMemcpy(out.data(), chunk, slots * sizeof(int), cudaMemcpyDeviceToHost) == cudaSuccess);
  REQUIRE(cudaMemcpy(seen.data(), grid, slots * sizeof(int), cudaMemcpyDeviceToHost) == cudaSuccess);
  CHECK(out == std::vector<int>{0, 1, 0, 1, 0, 1, 0, -1});
  CHECK(seen == std::vector<int>{70, 70, 70, 70, 70, 70, 71, -1});
  // One block over two sub-devices: only sub-device 0 gets work.
  REQUIRE(cudaMemset(grid, 0xff, slots * sizeof(int)) == cudaSuccess);
  gc2cl::launch(k_test_program, "placement", dim3(1U), dim3(32U), {gc2cl::global_arg(chunk), gc2cl::global_arg(grid)});
  REQUIRE(cudaMemcpy(seen.data(), grid, slots * sizeof(int), cudaMemcpyDeviceToHost) == cudaSuccess);
  CHECK(seen == std::vector<int>{11, -1, -1, -1, -1, -1, -1, -1});
  CHECK(cudaGetLastError() == cudaSuccess);
  cudaFree(chunk);
  cudaFree(grid);
}

TEST_CASE("GC2CL_CLUSTERS larger than the compute units is a clear error", "[cl][clusters]") {
  ScopedEnv env({{"GC2CL_CLUSTERS", "256"}});
  CHECK(gc2cl::initialize() == cudaErrorNotSupported);
  CHECK(std::string(gc2cl::last_error_detail()).find("GC2CL_CLUSTERS=256") != std::string::npos);
  cudaGetLastError();
}

TEST_CASE("copies through the host mapping give what copies on the queue give", "[cl][mapped]") {
  std::vector<double> queued, mapped, mapped_two;
  {
    ScopedEnv env({{"GC2CL_HOST_MAPPED", "0"}});
    gc2cl::RuntimeInfo info;
    REQUIRE(gc2cl::runtime_info(&info) == cudaSuccess);
    CHECK_FALSE(info.host_mapped);
    queued = workload();
    REQUIRE(cudaGetLastError() == cudaSuccess);
  }
  {
    ScopedEnv env({{"GC2CL_HOST_MAPPED", "1"}});
    gc2cl::RuntimeInfo info;
    REQUIRE(gc2cl::runtime_info(&info) == cudaSuccess);
    // PoCL's CPU device reports CL_DEVICE_HOST_UNIFIED_MEMORY; other devices keep the queue.
    if (info.platform_name.find("Portable Computing Language") != std::string::npos &&
        info.device_name.find("pthread") != std::string::npos) {
      CHECK(info.host_mapped);
    }
    if (!info.host_mapped) WARN("the device's memory is not the host's: both runs take the queue");
    mapped = workload();
    REQUIRE(cudaGetLastError() == cudaSuccess);
    // Idle-queue copies in every order: write, memset, launch, read twice, write over, read.
    const int n = 1000;
    std::vector<double> a(n, 2.0), back(n, 0.0), again(n, 0.0);
    double* g = nullptr;
    REQUIRE(cudaMalloc(&g, n * sizeof(double)) == cudaSuccess);
    REQUIRE(cudaDeviceSynchronize() == cudaSuccess);
    REQUIRE(cudaMemset(g, 0, n * sizeof(double)) == cudaSuccess);
    REQUIRE(cudaMemcpy(g + 10, a.data(), 100 * sizeof(double), cudaMemcpyHostToDevice) == cudaSuccess);
    gc2cl::launch(k_test_program, "scale", dim3(16U), dim3(64U),
                  {gc2cl::global_arg(g), gc2cl::scalar_arg<double>(1.5), gc2cl::scalar_arg<int>(n)});
    REQUIRE(cudaMemcpy(back.data(), g, n * sizeof(double), cudaMemcpyDeviceToHost) == cudaSuccess);
    REQUIRE(cudaMemcpy(again.data(), g, n * sizeof(double), cudaMemcpyDeviceToHost) == cudaSuccess);
    CHECK(back == again);
    CHECK(back[9] == 0.0);
    CHECK(back[10] == 3.0);
    CHECK(back[109] == 3.0);
    CHECK(back[110] == 0.0);
    REQUIRE(cudaMemcpy(g, a.data(), n * sizeof(double), cudaMemcpyHostToDevice) == cudaSuccess);
    gc2cl::launch(k_test_program, "scale", dim3(16U), dim3(64U),
                  {gc2cl::global_arg(g), gc2cl::scalar_arg<double>(0.5), gc2cl::scalar_arg<int>(n)});
    REQUIRE(cudaMemcpy(back.data(), g, n * sizeof(double), cudaMemcpyDeviceToHost) == cudaSuccess);
    CHECK(back == std::vector<double>(n, 1.0));
    // While a kernel runs on x: a copy to y (which nothing queued uses) may bypass the queue, one
    // to x must come after the kernel (its result is overwritten, not mixed in).
    double *x = nullptr, *y = nullptr;
    REQUIRE(cudaMalloc(&x, 256 * sizeof(double)) == cudaSuccess);
    REQUIRE(cudaMalloc(&y, n * sizeof(double)) == cudaSuccess);
    REQUIRE(cudaMemset(x, 0, 256 * sizeof(double)) == cudaSuccess);
    gc2cl::launch(k_test_program, "busy", 4U, 64U, {gc2cl::global_arg(x), gc2cl::scalar_arg<int>(200000)});
    REQUIRE(cudaMemcpy(y, a.data(), n * sizeof(double), cudaMemcpyHostToDevice) == cudaSuccess);
    const std::vector<double> sevens(256, 7.0);
    REQUIRE(cudaMemcpy(x, sevens.data(), 256 * sizeof(double), cudaMemcpyHostToDevice) == cudaSuccess);
    gc2cl::launch(k_test_program, "scale", dim3(16U), dim3(64U),
                  {gc2cl::global_arg(y), gc2cl::scalar_arg<double>(4.0), gc2cl::scalar_arg<int>(n)});
    std::vector<double> xs(256, 0.0);
    REQUIRE(cudaMemcpy(xs.data(), x, 256 * sizeof(double), cudaMemcpyDeviceToHost) == cudaSuccess);
    REQUIRE(cudaMemcpy(back.data(), y, n * sizeof(double), cudaMemcpyDeviceToHost) == cudaSuccess);
    CHECK(xs == sevens);
    CHECK(back == std::vector<double>(n, 8.0));
    REQUIRE(cudaFree(x) == cudaSuccess);
    REQUIRE(cudaFree(y) == cudaSuccess);
    REQUIRE(cudaFree(g) == cudaSuccess);
    mapped_two = workload();  // buffers reused from the pool, already mapped
    REQUIRE(cudaGetLastError() == cudaSuccess);
  }
  CHECK(queued == mapped);
  CHECK(queued == mapped_two);
}

TEST_CASE("both wait strategies give the same results", "[cl][wait]") {
  std::vector<double> block_result, poll_result;
  {
    ScopedEnv env({{"GC2CL_WAIT", "block"}});
    gc2cl::RuntimeInfo info;
    REQUIRE(gc2cl::runtime_info(&info) == cudaSuccess);
    CHECK(info.wait == gc2cl::WaitStrategy::block);
    block_result = workload();
    REQUIRE(cudaDeviceSynchronize() == cudaSuccess);
  }
  {
    ScopedEnv env({{"GC2CL_WAIT", "poll"}});
    gc2cl::RuntimeInfo info;
    REQUIRE(gc2cl::runtime_info(&info) == cudaSuccess);
    CHECK(info.wait == gc2cl::WaitStrategy::poll);
    poll_result = workload();
    // a longer kernel, then a synchronisation point that has to wait for it
    double* x = nullptr;
    cudaMalloc(&x, 256 * sizeof(double));
    cudaMemset(x, 0, 256 * sizeof(double));
    gc2cl::launch(k_test_program, "busy", 4U, 64U, {gc2cl::global_arg(x), gc2cl::scalar_arg<int>(20000)});
    REQUIRE(cudaDeviceSynchronize() == cudaSuccess);
    double v = 0.0;
    cudaMemcpy(&v, x + 255, sizeof v, cudaMemcpyDeviceToHost);
    CHECK(v > 0.0);
    cudaFree(x);
    REQUIRE(cudaGetLastError() == cudaSuccess);
  }
  CHECK(block_result == poll_result);
  {
    ScopedEnv env({{"GC2CL_WAIT", "poll"}, {"GC2CL_CLUSTERS", "2"}});
    if (gc2cl::initialize() == cudaSuccess) {
      CHECK(workload() == block_result);
      CHECK(cudaDeviceSynchronize() == cudaSuccess);
    }
    cudaGetLastError();
  }
}

TEST_CASE("a saved program binary is loaded with GC2CL_PROGRAM_BINARY=1", "[cl][binary]") {
  const std::string dir = scratch_dir() + "/binary";
  mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/test_kernels.pocl";
  std::remove(path.c_str());
  std::vector<double> from_source;
  {
    ScopedEnv env({});
    REQUIRE(gc2cl::save_program_binary(k_test_program, path.c_str()) == cudaSuccess);
    from_source = workload();
  }
  struct stat st{};
  REQUIRE(stat(path.c_str(), &st) == 0);
  CHECK(st.st_size > 0);
  {
    ScopedEnv env({{"GC2CL_PROGRAM_BINARY", "1"}, {"GC2CL_KERNEL_DIR", dir}});
    const std::vector<double> from_binary = workload();
    REQUIRE(cudaGetLastError() == cudaSuccess);
    CHECK(gc2cl::program_origin(k_test_program) == "binary " + path);
    CHECK(from_binary == from_source);
  }
  {
    // without the switch the source is used even though the binary is there
    ScopedEnv env({{"GC2CL_KERNEL_DIR", dir}});
    workload();
    CHECK(gc2cl::program_origin(k_test_program).find("source ") == 0);
  }
  {
    // a corrupt binary is an error with the OpenCL name, not a crash
    std::FILE* f = std::fopen(path.c_str(), "wb");
    std::fputs("not a binary", f);
    std::fclose(f);
    ScopedEnv env({{"GC2CL_PROGRAM_BINARY", "1"}, {"GC2CL_KERNEL_DIR", dir}});
    gc2cl::launch(k_test_program, "scale", 1U, 1U, {});
    const cudaError_t e = cudaGetLastError();
    CHECK(e != cudaSuccess);
    CHECK(std::string(gc2cl::last_error_detail()).find(path) != std::string::npos);
  }
}

TEST_CASE("GC2CL_SAVE_BINARY=1 writes NAME.pocl beside the kernels", "[cl][binary]") {
  const std::string dir = scratch_dir() + "/autosave";
  mkdir(dir.c_str(), 0755);
  // copy the .cl and its include into the scratch folder so the binary lands there
  for (const char* name : {"test_kernels.cl", "test_kernel_types.h"}) {
    std::FILE* in = std::fopen((std::string(GC2CL_TEST_KERNEL_DIR) + "/" + name).c_str(), "rb");
    std::FILE* out = std::fopen((dir + "/" + name).c_str(), "wb");
    REQUIRE(in);
    REQUIRE(out);
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, in)) > 0) std::fwrite(buf, 1, n, out);
    std::fclose(in);
    std::fclose(out);
  }
  gc2cl::RuntimeInfo info;
  {
    ScopedEnv env({{"GC2CL_SAVE_BINARY", "1"}, {"GC2CL_KERNEL_DIR", dir}});
    REQUIRE(gc2cl::runtime_info(&info) == cudaSuccess);
    workload();
    REQUIRE(cudaGetLastError() == cudaSuccess);
  }
  const bool pocl = info.platform_name.find("Portable Computing Language") != std::string::npos;
  const std::string path = dir + (pocl ? "/test_kernels.pocl" : "/test_kernels.clbin");
  struct stat st{};
  REQUIRE(stat(path.c_str(), &st) == 0);
  {
    ScopedEnv env({{"GC2CL_PROGRAM_BINARY", "1"}, {"GC2CL_KERNEL_DIR", dir}});
    workload();
    CHECK(gc2cl::program_origin(k_test_program) == "binary " + path);
    CHECK(cudaGetLastError() == cudaSuccess);
  }
}

TEST_CASE("GC2CL_PROFILE=1 times every kernel and transfer", "[cl][profile]") {
  ScopedEnv env({{"GC2CL_PROFILE", "1"}});
  CHECK_FALSE(gc2cl::profile_snapshot().enabled);  // not initialised yet: nothing recorded
  workload();
  REQUIRE(cudaGetLastError() == cudaSuccess);
  gc2cl::ProfileSnapshot snap = gc2cl::profile_snapshot();
  REQUIRE(snap.enabled);
  auto find = [&](const std::string& name) -> const gc2cl::ProfileEntry* {
    for (const auto& e : snap.entries)
      if (e.name == name) return &e;
    return nullptr;
  };
  REQUIRE(find("scale") != nullptr);
  CHECK(find("scale")->count == 1);
  CHECK(find("scale")->kind == gc2cl::ProfileKind::kernel);
  REQUIRE(find("count") != nullptr);
  CHECK(find("count")->count == 2);
  REQUIRE(find("HtoD") != nullptr);
  CHECK(find("HtoD")->count == 2);
  CHECK(find("HtoD")->bytes == 2 * 3000 * sizeof(double));
  REQUIRE(find("HtoD(args)") != nullptr);
  REQUIRE(find("DtoH") != nullptr);
  CHECK(find("DtoH")->count == 10);
  REQUIRE(find("memset") != nullptr);
  CHECK(snap.kernel_count == 7);
  CHECK(snap.kernel_ms > 0.0);
  CHECK(snap.transfer_count == 2 + 1 + 10 + 1);
  gc2cl::profile_reset();
  snap = gc2cl::profile_snapshot();
  CHECK(snap.kernel_count == 0);
  CHECK(snap.entries.empty());
}

TEST_CASE("profiling also works across sub-devices", "[cl][profile][clusters]") {
  ScopedEnv env({{"GC2CL_PROFILE", "1"}, {"GC2CL_CLUSTERS", "2"}});
  if (gc2cl::initialize() != cudaSuccess) {
    cudaGetLastError();
    return;
  }
  workload();
  const gc2cl::ProfileSnapshot snap = gc2cl::profile_snapshot();
  CHECK(snap.kernel_count == 7);  // one entry per launch, spanning its chunks
  CHECK(cudaGetLastError() == cudaSuccess);
}
