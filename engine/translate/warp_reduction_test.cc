// GPU Coder's warp reduction templates: what is recognised and rewritten, and what stays reported
// (a call not every work-item reaches, a template edited by hand). The rewrite's results are
// checked on a device by the golden case tests/golden/warp_reduction (run_main.cc).
#include <catch2/catch.hpp>

#include "translate/split_for_test.h"

using namespace gc2cl;

namespace {

const char* k_helpers = R"(
static __device__ int shflDown1(int in1, unsigned int offset, unsigned int mask)
{
  in1 = __shfl_down_sync(mask, in1, offset);
  return in1;
}

static __device__ int threadGroupReduction(int val, unsigned int lane, unsigned int mask)
{
  unsigned int activeSize;
  unsigned int offset;
  activeSize = __popc(mask);
  offset = (activeSize + 1U) / 2U;
  while (activeSize > 1U) {
    int other;
    other = shflDown1(val, offset, mask);
    if (lane + offset < activeSize) {
      val += other;
    }

    activeSize = offset;
    offset = (offset + 1U) / 2U;
  }

  return val;
}

static __device__ int workGroupReduction(int val, unsigned int mask, unsigned int numActiveWarps)
{
  __shared__ int shared[32];
  unsigned int lane;
  unsigned int thBlkId;
  thBlkId = static_cast<unsigned int>(mwGetThreadIndexWithinBlock());
  lane = thBlkId % warpSize;
  thBlkId /= warpSize;
  val = threadGroupReduction(val, lane, mask);
  if (lane == 0U) {
    shared[thBlkId] = val;
  }

  __syncthreads();
  mask = __ballot_sync(MAX_uint32_T, lane < numActiveWarps);
  val = shared[lane];
  if (thBlkId == 0U) {
    val = threadGroupReduction(val, lane, mask);
  }

  return val;
}
)";

SplitResult split_result(const std::string& cu) { return split(cu).result; }

std::string device_text(const std::string& cu) { return split(cu).device; }

const KernelRecord& kernel(const SplitResult& r, const std::string& name) {
  for (const KernelRecord& k : r.kernels)
    if (k.name == name) return k;
  FAIL("no kernel " << name);
  return r.kernels.front();
}

}  // namespace

TEST_CASE("warp reduction: GPU Coder's templates are rewritten with kernel-scope __local scratch") {
  const std::string cu = std::string(k_helpers) + R"(
static __global__ __launch_bounds__(256, 1) void k(const int x[100], int *out)
{
  unsigned int threadId;
  unsigned int mask;
  int v;
  threadId = static_cast<unsigned int>(mwGetGlobalThreadIndex());
  v = 0;
  if (threadId < 100U) {
    v = x[threadId];
  }

  mask = __ballot_sync(MAX_uint32_T, threadId < 100U);
  v = workGroupReduction(v, mask, 4U);
  if (static_cast<unsigned int>(mwGetThreadIndexWithinBlock()) == 0U) {
    atomicAdd(&out[0], v);
  }
}
)";
  const SplitResult r = split_result(cu);
  CHECK(kernel(r, "k").status == "translated");
  const std::string cl = device_text(cu);
  CHECK(cl.find("__local ulong gc2cl_lanes[256];") != std::string::npos);
  CHECK(cl.find("__local ulong gc2cl_partials[32];") != std::string::npos);
  CHECK(cl.find("__local uint gc2cl_votes[256];") != std::string::npos);
  CHECK(cl.find("mask = gc2cl_ballot(MAX_uint32_T, threadId < 100U, gc2cl_votes);") != std::string::npos);
  CHECK(cl.find("v = workGroupReduction(v, mask, 4U, gc2cl_partials, gc2cl_lanes, gc2cl_votes);") !=
        std::string::npos);
  // The shuffle helper is gone; no warp primitive or __shared__ is left for the rules to report.
  CHECK(cl.find("shflDown1") == std::string::npos);
  CHECK(cl.find("__shfl_down_sync(") == std::string::npos);
  CHECK(cl.find("__shared__ int shared[32];") == std::string::npos);
  // The second tree runs in every warp; warp 0 keeps it.
  CHECK(cl.find("gc2cl_total = threadGroupReduction(val, lane, mask, gc2cl_lanes);") != std::string::npos);
  CHECK(cl.find("if (widx == 0U) {\n    val = gc2cl_total;") != std::string::npos);
}

TEST_CASE("warp reduction: a call that not every work-item reaches is reported") {
  const std::string cu = std::string(k_helpers) + R"(
static __global__ __launch_bounds__(64, 1) void k(const int x[64], int *out)
{
  unsigned int mask;
  int v;
  v = x[mwGetGlobalThreadIndex()];
  mask = __ballot_sync(MAX_uint32_T, true);
  if (v > 0) {
    v = workGroupReduction(v, mask, 2U);
  }
  out[0] = v;
}

static __global__ __launch_bounds__(64, 1) void k2(const int x[64], int *out)
{
  unsigned int mask;
  if (mwGetGlobalThreadIndex() > 10UL) return;
  mask = __ballot_sync(MAX_uint32_T, true);
  out[0] = (int)mask;
}
)";
  const SplitResult r = split_result(cu);
  CHECK(kernel(r, "k").status == "unsupported");
  CHECK(kernel(r, "k").reason.find("inside a block of control flow") != std::string::npos);
  CHECK(kernel(r, "k2").status == "unsupported");
  CHECK(kernel(r, "k2").reason.find("__ballot_sync is called after a return") != std::string::npos);
}

TEST_CASE("warp reduction: uniform loops and finished conditions do not stop a primitive") {
  const std::string cu = R"(
static __global__ __launch_bounds__(64, 1) void k(const float x[64], float *out, int n)
{
  float s;
  unsigned int m;
  int i;
  i = static_cast<int>(mwGetGlobalThreadIndex());
  s = x[i];
  for (int o = 16; o > 0; o >>= 1) {
    s += __shfl_xor_sync(MAX_uint32_T, s, o);
  }
  m = static_cast<unsigned int>(__any_sync(MAX_uint32_T, (i < n) && (s > 0.0F))) |
      static_cast<unsigned int>(__all_sync(MAX_uint32_T, i < n));
  out[i] = s + static_cast<float>(m);
}

static __global__ __launch_bounds__(64, 1) void k2(const float x[64], float *out, int n)
{
  float s;
  s = x[0];
  for (int o = 16; o > n; o >>= 1) {
    s += __shfl_xor_sync(MAX_uint32_T, s, o);
  }
  out[0] = (n > 0) && __all_sync(MAX_uint32_T, s > 0.0F) ? s : 0.0F;
}
)";
  const SplitResult r = split_result(cu);
  CHECK(kernel(r, "k").status == "translated");
  // A loop bound that is a kernel argument is the same for every work-item, but gc2cl does not
  // prove uniformity: only literals and the loop variable make a loop head uniform.
  CHECK(kernel(r, "k2").status == "unsupported");
  CHECK(kernel(r, "k2").reason.find("inside a block of control flow") != std::string::npos);
}

TEST_CASE("warp reduction: a template that differs from GPU Coder's is not rewritten") {
  std::string cu = k_helpers;
  // A hand edit: the tree's halving step changed. The helper keeps its shuffle and is reported.
  cu.replace(cu.find("offset = (offset + 1U) / 2U;"), 28, "offset = offset / 2U;");
  cu += R"(
static __global__ __launch_bounds__(64, 1) void k(const int x[64], int *out)
{
  unsigned int mask;
  int v;
  v = x[mwGetGlobalThreadIndex()];
  mask = __ballot_sync(MAX_uint32_T, true);
  v = workGroupReduction(v, mask, 2U);
  out[0] = v;
}
)";
  const std::string cl = device_text(cu);
  CHECK(cl.find("__shfl_down_sync(") != std::string::npos);  // left for warp/shuffle to report
  CHECK(cl.find("gc2cl_lanes") == std::string::npos);
}
