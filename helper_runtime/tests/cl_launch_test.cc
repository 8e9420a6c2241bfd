// gc2cl::launch on a real device: 1-D and 2-D NDRanges, the mw* index helpers, scalars of every
// width, pointer arguments at offsets (sub-buffers), packed arguments, symbols as kernel
// arguments, embedded source, and the launch error paths.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "MWLaunchParametersUtilities.hpp"
#include "opencl_helper.h"
#include "test_env.h"
#include "test_kernel_types.h"

namespace {
std::string detail() { return gc2cl::last_error_detail(); }
}  // namespace

TEST_CASE("1-D launch with scalars by value", "[cl][launch]") {
  ScopedEnv env({});
  const int n = 1000;
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = i;
  double (*gpu_x)[1000];
  REQUIRE(cudaMalloc(&gpu_x, sizeof(double[1000])) == cudaSuccess);
  REQUIRE(cudaMemcpy(*gpu_x, x.data(), sizeof(double[1000]), cudaMemcpyHostToDevice) == cudaSuccess);
  gc2cl::launch(k_test_program, "scale", dim3(4U, 1U, 1U), dim3(256U, 1U, 1U),
                {gc2cl::global_arg(*gpu_x), gc2cl::scalar_arg<double>(3.0), gc2cl::scalar_arg<int>(n)});
  REQUIRE(cudaGetLastError() == cudaSuccess);
  REQUIRE(cudaMemcpy(x.data(), *gpu_x, sizeof(double[1000]), cudaMemcpyDeviceToHost) == cudaSuccess);
  for (int i = 0; i < n; ++i) REQUIRE(x[i] == 3.0 * i);
  CHECK(gc2cl::program_origin(k_test_program).find("source ") == 0);
  cudaFree(*gpu_x);
}

TEST_CASE("scalar widths reach the kernel intact", "[cl][launch]") {
  ScopedEnv env({});
  unsigned char* gpu = nullptr;
  REQUIRE(cudaMalloc(&gpu, 8) == cudaSuccess);
  const bool flag = true;
  gc2cl::launch(k_test_program, "bytes", 1U, 1U,
                {gc2cl::global_arg(gpu), gc2cl::scalar_arg<unsigned char>(flag), gc2cl::scalar_arg<signed char>(-2),
                 gc2cl::scalar_arg<unsigned short>(0xAB00), gc2cl::scalar_arg<long long>(0x5500000000LL),
                 gc2cl::scalar_arg<float>(2.5f)});
  unsigned char out[5] = {};
  REQUIRE(cudaMemcpy(out, gpu, 5, cudaMemcpyDeviceToHost) == cudaSuccess);
  CHECK(out[0] == 1);
  CHECK(out[1] == 0xFE);
  CHECK(out[2] == 0xAB);
  CHECK(out[3] == 0x55);
  CHECK(out[4] == 25);
  cudaFree(gpu);
  CHECK(cudaGetLastError() == cudaSuccess);
}

TEST_CASE("grid-stride loop sized by mwGetLaunchParameters1D", "[cl][launch]") {
  ScopedEnv env({});
  const int n = 5000;
  std::vector<double> a(n), b(n), c(n, 0.0);
  for (int i = 0; i < n; ++i) {
    a[i] = i;
    b[i] = 2 * i;
  }
  double *ga, *gb, *gc;
  REQUIRE(cudaMalloc(&ga, n * sizeof(double)) == cudaSuccess);
  REQUIRE(cudaMalloc(&gb, n * sizeof(double)) == cudaSuccess);
  REQUIRE(cudaMalloc(&gc, n * sizeof(double)) == cudaSuccess);
  cudaMemcpy(ga, a.data(), n * sizeof(double), cudaMemcpyHostToDevice);
  cudaMemcpy(gb, b.data(), n * sizeof(double), cudaMemcpyHostToDevice);
  dim3 grid, block;
  const bool valid = mwGetLaunchParameters1D(static_cast<double>(n), &grid, &block, 1024U, 65535U);
  REQUIRE(valid);
  // a deliberately small grid: the stride loop covers the rest
  grid.x = 2U;
  gc2cl::launch(k_test_program, "grid_stride_add", grid, block,
                {gc2cl::global_arg(ga), gc2cl::global_arg(gb), gc2cl::global_arg(gc), gc2cl::scalar_arg<int>(n)});
  REQUIRE(cudaMemcpy(c.data(), gc, n * sizeof(double), cudaMemcpyDeviceToHost) == cudaSuccess);
  for (int i = 0; i < n; ++i) REQUIRE(c[i] == 3.0 * i);
  cudaFree(ga);
  cudaFree(gb);
  cudaFree(gc);
  CHECK(cudaGetLastError() == cudaSuccess);
}

TEST_CASE("2-D launch", "[cl][launch]") {
  ScopedEnv env({});
  const int width = 45, height = 20;
  int* gpu = nullptr;
  REQUIRE(cudaMalloc(&gpu, width * height * sizeof(int)) == cudaSuccess);
  REQUIRE(cudaMemset(gpu, 0, width * height * sizeof(int)) == cudaSuccess);
  gc2cl::launch(k_test_program, "index2d", dim3(3U, 3U, 1U), dim3(16U, 8U, 1U),
                {gc2cl::global_arg(gpu), gc2cl::scalar_arg<int>(width), gc2cl::scalar_arg<int>(height)});
  std::vector<int> out(width * height);
  REQUIRE(cudaMemcpy(out.data(), gpu, out.size() * sizeof(int), cudaMemcpyDeviceToHost) == cudaSuccess);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) REQUIRE(out[y * width + x] == y * 1000 + x);
  cudaFree(gpu);
  CHECK(cudaGetLastError() == cudaSuccess);
}

TEST_CASE("mw index helpers follow GPU Coder's definitions", "[cl][launch][device]") {
  ScopedEnv env({});
  const dim3 grid(3U, 2U, 1U), block(4U, 2U, 1U);
  const int total = 3 * 2 * 4 * 2;
  uint64_t *gidx, *gtotal;
  int *gblock, *gthread, *gper, *gblocks;
  unsigned char* glast;
  REQUIRE(cudaMalloc(&gidx, total * 8) == cudaSuccess);
  REQUIRE(cudaMalloc(&gtotal, total * 8) == cudaSuccess);
  REQUIRE(cudaMalloc(&gblock, total * 4) == cudaSuccess);
  REQUIRE(cudaMalloc(&gthread, total * 4) == cudaSuccess);
  REQUIRE(cudaMalloc(&gper, total * 4) == cudaSuccess);
  REQUIRE(cudaMalloc(&gblocks, total * 4) == cudaSuccess);
  REQUIRE(cudaMalloc(&glast, total) == cudaSuccess);
  gc2cl::launch(k_test_program, "ids", grid, block,
                {gc2cl::global_arg(gidx), gc2cl::global_arg(gblock), gc2cl::global_arg(gthread),
                 gc2cl::global_arg(gtotal), gc2cl::global_arg(gper), gc2cl::global_arg(gblocks),
                 gc2cl::global_arg(glast)});
  std::vector<uint64_t> idx(total), tot(total);
  std::vector<int> blk(total), thr(total), per(total), blocks(total);
  std::vector<unsigned char> last(total);
  cudaMemcpy(idx.data(), gidx, total * 8, cudaMemcpyDeviceToHost);
  cudaMemcpy(tot.data(), gtotal, total * 8, cudaMemcpyDeviceToHost);
  cudaMemcpy(blk.data(), gblock, total * 4, cudaMemcpyDeviceToHost);
  cudaMemcpy(thr.data(), gthread, total * 4, cudaMemcpyDeviceToHost);
  cudaMemcpy(per.data(), gper, total * 4, cudaMemcpyDeviceToHost);
  cudaMemcpy(blocks.data(), gblocks, total * 4, cudaMemcpyDeviceToHost);
  cudaMemcpy(last.data(), glast, total, cudaMemcpyDeviceToHost);
  REQUIRE(cudaGetLastError() == cudaSuccess);
  // CUDA's definition, evaluated on the host: block b = bx + by*gx, thread t = tx + ty*bx_size,
  // global = b * threads_per_block + t.
  for (unsigned by = 0; by < grid.y; ++by)
    for (unsigned bx = 0; bx < grid.x; ++bx)
      for (unsigned ty = 0; ty < block.y; ++ty)
        for (unsigned tx = 0; tx < block.x; ++tx) {
          const unsigned b = bx + by * grid.x;
          const unsigned t = tx + ty * block.x;
          const unsigned g = b * 8 + t;
          INFO("block (" << bx << "," << by << ") thread (" << tx << "," << ty << ")");
          REQUIRE(idx[g] == g);
          CHECK(blk[g] == static_cast<int>(b));
          CHECK(thr[g] == static_cast<int>(t));
          CHECK(tot[g] == static_cast<uint64_t>(total));
          CHECK(per[g] == 8);
          CHECK(blocks[g] == 6);
          CHECK(last[g] == ((bx == 2 && by == 1) ? 1 : 0));
        }
  for (void* p : {static_cast<void*>(gidx), static_cast<void*>(gtotal), static_cast<void*>(gblock),
                  static_cast<void*>(gthread), static_cast<void*>(gper), static_cast<void*>(gblocks),
                  static_cast<void*>(glast)})
    cudaFree(p);
}

TEST_CASE("pointer arguments inside an allocation", "[cl][launch][offsets]") {
  ScopedEnv env({});
  double (*gpu_x)[64];
  REQUIRE(cudaMalloc(&gpu_x, sizeof(double[64])) == cudaSuccess);
  std::vector<double> x(64, 1.0);
  cudaMemcpy(*gpu_x, x.data(), sizeof(double[64]), cudaMemcpyHostToDevice);
  // 16 doubles = 128 bytes: a multiple of PoCL's base address alignment -> sub-buffer
  for (int round = 0; round < 2; ++round) {  // second round reuses the cached sub-buffer
    gc2cl::launch(k_test_program, "scale", 1U, 32U,
                  {gc2cl::global_arg(&(*gpu_x)[16]), gc2cl::scalar_arg<double>(2.0), gc2cl::scalar_arg<int>(16)});
  }
  REQUIRE(cudaGetLastError() == cudaSuccess);
  cudaMemcpy(x.data(), *gpu_x, sizeof(double[64]), cudaMemcpyDeviceToHost);
  for (int i = 0; i < 64; ++i) REQUIRE(x[i] == ((i >= 16 && i < 32) ? 4.0 : 1.0));
  // 1 double = 8 bytes: no sub-buffer can start there; the kernel works on a staged copy of the
  // allocation's tail, copied back in order (GPU Coder's `&(*gpu_x)[100 * k]` slices).
  for (int k = 1; k < 4; ++k) {  // slices 1..3 of 3 doubles, back to back, without synchronising
    gc2cl::launch(k_test_program, "scale", 1U, 32U,
                  {gc2cl::global_arg(*gpu_x + 3 * k - 2), gc2cl::scalar_arg<double>(3.0), gc2cl::scalar_arg<int>(3)});
  }
  REQUIRE(cudaGetLastError() == cudaSuccess);
  cudaMemcpy(x.data(), *gpu_x, sizeof(double[64]), cudaMemcpyDeviceToHost);
  CHECK(x[0] == 1.0);
  for (int i = 1; i < 10; ++i) CHECK(x[i] == 3.0);
  CHECK(x[10] == 1.0);
  for (int i = 16; i < 32; ++i) CHECK(x[i] == 4.0);  // the rest of the allocation is unchanged
  // Two arguments reaching the same allocation cannot be given diverging copies: refused.
  gc2cl::launch(k_test_program, "grid_stride_add", 1U, 32U,
                {gc2cl::global_arg(*gpu_x + 1), gc2cl::global_arg(*gpu_x + 2), gc2cl::global_arg(*gpu_x + 40),
                 gc2cl::scalar_arg<int>(4)});
  CHECK(cudaGetLastError() == cudaErrorMisalignedAddress);
  CHECK(detail().find("cudaErrorMisalignedAddress: kernel 'grid_stride_add' argument 0: offset 8 into its "
                      "allocation is not a multiple") == 0);
  cudaMemcpy(x.data(), *gpu_x, sizeof(double[64]), cudaMemcpyDeviceToHost);
  CHECK(x[40] == 1.0);  // the refused launch did not run
  cudaFree(*gpu_x);
  // the sub-buffer died with its parent: a new allocation at an offset works again
  double* fresh = nullptr;
  REQUIRE(cudaMalloc(&fresh, 64 * sizeof(double)) == cudaSuccess);
  cudaMemcpy(fresh, x.data(), 64 * sizeof(double), cudaMemcpyHostToDevice);
  gc2cl::launch(k_test_program, "scale", 1U, 32U,
                {gc2cl::global_arg(fresh + 32), gc2cl::scalar_arg<double>(0.5), gc2cl::scalar_arg<int>(1)});
  double v = 0.0;
  cudaMemcpy(&v, fresh + 32, sizeof v, cudaMemcpyDeviceToHost);
  CHECK(v == 0.5);
  cudaFree(fresh);
  CHECK(cudaGetLastError() == cudaSuccess);
}

TEST_CASE("packed arguments are uploaded per launch", "[cl][launch][packed]") {
  ScopedEnv env({});
  const int n = 100;
  std::vector<double> x(n), y(n, 1.0);
  for (int i = 0; i < n; ++i) x[i] = i;
  double *gx, *gy;
  cudaMalloc(&gx, n * sizeof(double));
  cudaMalloc(&gy, n * sizeof(double));
  cudaMemcpy(gx, x.data(), n * sizeof(double), cudaMemcpyHostToDevice);
  cudaMemcpy(gy, y.data(), n * sizeof(double), cudaMemcpyHostToDevice);
  // Several launches without a synchronisation in between, each with different packed values:
  // each launch must see its own struct (the staging keeps them apart).
  for (int k = 1; k <= 3; ++k) {
    packed_axpy_args args{};
    args.a = k;
    args.n = n - k;  // last k elements untouched by launch k
    args.flag = 1;
    gc2cl::launch(k_test_program, "packed_axpy", 1U, 128U,
                  {gc2cl::global_arg(gx), gc2cl::packed_arg(&args, sizeof args), gc2cl::global_arg(gy)});
  }
  {
    packed_axpy_args off{};
    off.a = 1000.0;
    off.n = n;
    off.flag = 0;
    gc2cl::launch(k_test_program, "packed_axpy", 1U, 128U,
                  {gc2cl::global_arg(gx), gc2cl::packed_arg(&off, sizeof off), gc2cl::global_arg(gy)});
  }
  REQUIRE(cudaGetLastError() == cudaSuccess);
  cudaMemcpy(y.data(), gy, n * sizeof(double), cudaMemcpyDeviceToHost);
  for (int i = 0; i < n; ++i) {
    double expect = 1.0;
    for (int k = 1; k <= 3; ++k)
      if (i < n - k) expect += k * x[i];
    REQUIRE(y[i] == expect);
  }
  cudaFree(gx);
  cudaFree(gy);
}

TEST_CASE("a symbol passed to a kernel", "[cl][launch][symbols]") {
  ScopedEnv env({});
  const float table[4] = {1, 2, 3, 4};
  REQUIRE(cudaMemcpyToSymbol("table", table, sizeof table, 0ULL, cudaMemcpyHostToDevice) == cudaSuccess);
  float* out = nullptr;
  cudaMalloc(&out, 8 * sizeof(float));
  gc2cl::launch(k_test_program, "lookup", 1U, 32U,
                {gc2cl::global_arg(gc2cl::symbol_address("table", sizeof table)), gc2cl::global_arg(out),
                 gc2cl::scalar_arg<int>(8)});
  float host[8];
  cudaMemcpy(host, out, sizeof host, cudaMemcpyDeviceToHost);
  for (int i = 0; i < 8; ++i) CHECK(host[i] == table[i % 4] * 2.0f);
  cudaFree(out);
  CHECK(cudaGetLastError() == cudaSuccess);
}

TEST_CASE("embedded source programs", "[cl][launch]") {
  ScopedEnv env({});
  static const char* const k_source =
      "#include \"gc2cl_device.h\"\n"
      "__kernel void fill_index(__global int32_T* out) { out[mwGetGlobalThreadIndex()] = (int)mwGetGlobalThreadIndex(); }\n";
  static const gc2cl::ProgramRef embedded{"embedded_test.cl", k_source};
  int* gpu = nullptr;
  cudaMalloc(&gpu, 64 * sizeof(int));
  gc2cl::launch(embedded, "fill_index", 2U, 32U, {gc2cl::global_arg(gpu)});
  int host[64];
  cudaMemcpy(host, gpu, sizeof host, cudaMemcpyDeviceToHost);
  for (int i = 0; i < 64; ++i) REQUIRE(host[i] == i);
  CHECK(gc2cl::program_origin(embedded) == "embedded source");
  cudaFree(gpu);
  CHECK(cudaGetLastError() == cudaSuccess);
}

TEST_CASE("launch errors are recorded for cudaGetLastError", "[cl][launch][errors]") {
  ScopedEnv env({});
  double* gpu = nullptr;
  cudaMalloc(&gpu, 64 * sizeof(double));
  char host[8];

  gc2cl::launch(k_test_program, "no_such_kernel", 1U, 32U, {gc2cl::global_arg(gpu)});
  CHECK(cudaGetLastError() == cudaErrorInvalidDeviceFunction);
  CHECK(detail().find("kernel 'no_such_kernel' in ") != std::string::npos);
  CHECK(detail().find("CL_INVALID_KERNEL_NAME") != std::string::npos);
  CHECK(detail().find("scale") != std::string::npos);  // lists the kernels it has

  gc2cl::launch(k_test_program, "scale", 1U, 32U, {gc2cl::global_arg(gpu)});
  CHECK(cudaGetLastError() == cudaErrorInvalidValue);
  CHECK(detail() == "cudaErrorInvalidValue: launch of kernel 'scale': 1 arguments given, the kernel takes 3");

  gc2cl::launch(k_test_program, "scale", dim3(0U), 32U,
                {gc2cl::global_arg(gpu), gc2cl::scalar_arg<double>(1.0), gc2cl::scalar_arg<int>(1)});
  CHECK(cudaGetLastError() == cudaErrorInvalidConfiguration);
  CHECK(detail().find("grid (0,1,1) block (32,1,1)") != std::string::npos);

  gc2cl::launch(k_test_program, "scale", 1U, 32U,
                {gc2cl::global_arg(host), gc2cl::scalar_arg<double>(1.0), gc2cl::scalar_arg<int>(1)});
  CHECK(cudaGetLastError() == cudaErrorInvalidDevicePointer);
  CHECK(detail().find("kernel 'scale' argument 0: ") != std::string::npos);

  gc2cl::launch(k_test_program, "scale", 1U, 100000U,
                {gc2cl::global_arg(gpu), gc2cl::scalar_arg<double>(1.0), gc2cl::scalar_arg<int>(1)});
  CHECK(cudaGetLastError() == cudaErrorInvalidConfiguration);
  CHECK(detail().find("CL_INVALID_WORK_GROUP_SIZE") != std::string::npos);

  static const gc2cl::ProgramRef missing{"does_not_exist.cl", nullptr};
  gc2cl::launch(missing, "k", 1U, 1U, {});
  CHECK(cudaGetLastError() == cudaErrorFileNotFound);
  CHECK(detail().find("kernel source 'does_not_exist.cl' not found (looked at: ") != std::string::npos);

  static const gc2cl::ProgramRef broken{"broken.cl", nullptr};
  gc2cl::launch(broken, "broken", 1U, 1U, {gc2cl::global_arg(gpu)});
  CHECK(cudaGetLastError() == cudaErrorInvalidSource);
  CHECK(detail().find("CL_BUILD_PROGRAM_FAILURE") != std::string::npos);
  CHECK(detail().find("build log:") != std::string::npos);
  CHECK(detail().find("undefined_identifier_gc2cl") != std::string::npos);

  // the runtime still works after all that
  gc2cl::launch(k_test_program, "scale", 1U, 32U,
                {gc2cl::global_arg(gpu), gc2cl::scalar_arg<double>(1.0), gc2cl::scalar_arg<int>(1)});
  CHECK(cudaDeviceSynchronize() == cudaSuccess);
  CHECK(cudaGetLastError() == cudaSuccess);
  cudaFree(gpu);
}

TEST_CASE("managed memory: host writes, kernels read and write, synchronize brings it back",
          "[cl][launch][managed]") {
  ScopedEnv env({});
  const int n = 777;
  double* x = nullptr;
  REQUIRE(cudaMallocManaged(&x, n * sizeof(double)) == cudaSuccess);
  REQUIRE(x != nullptr);
  CHECK_FALSE(gc2cl::is_device_pointer(x));  // real host memory
  for (int i = 0; i < n; ++i) x[i] = i - 100;  // the host writes it directly
  // Two launches in a row: the second must see the first's result, not the host's stale copy.
  gc2cl::launch(k_test_program, "scale", dim3(4U, 1U, 1U), dim3(256U, 1U, 1U),
                {gc2cl::global_arg(x), gc2cl::scalar_arg<double>(2.0), gc2cl::scalar_arg<int>(n)});
  gc2cl::launch(k_test_program, "scale", dim3(4U, 1U, 1U), dim3(256U, 1U, 1U),
                {gc2cl::global_arg(x + 1), gc2cl::scalar_arg<double>(-1.5), gc2cl::scalar_arg<int>(n - 1)});
  REQUIRE(cudaGetLastError() == cudaSuccess);
  REQUIRE(cudaDeviceSynchronize() == cudaSuccess);
  int bad = 0;
  for (int i = 0; i < n; ++i) bad += x[i] != (i == 0 ? 2.0 * (i - 100) : -3.0 * (i - 100));
  CHECK(bad == 0);
  // The host changes it again; a cudaMemcpy from it and a launch both see the change.
  x[5] = 1234.0;
  double* d = nullptr;
  REQUIRE(cudaMalloc(&d, n * sizeof(double)) == cudaSuccess);
  REQUIRE(cudaMemcpy(d, x, n * sizeof(double), cudaMemcpyDefault) == cudaSuccess);
  double back = 0.0;
  REQUIRE(cudaMemcpy(&back, d + 5, sizeof back, cudaMemcpyDeviceToHost) == cudaSuccess);
  CHECK(back == 1234.0);
  gc2cl::launch(k_test_program, "scale", dim3(1U, 1U, 1U), dim3(256U, 1U, 1U),
                {gc2cl::global_arg(x), gc2cl::scalar_arg<double>(0.5), gc2cl::scalar_arg<int>(8)});
  REQUIRE(cudaDeviceSynchronize() == cudaSuccess);
  CHECK(x[5] == 617.0);
  CHECK(cudaFree(d) == cudaSuccess);
  CHECK(cudaFree(x) == cudaSuccess);
  CHECK(cudaFree(x) == cudaErrorInvalidDevicePointer);  // freed once only
  cudaGetLastError();
}
