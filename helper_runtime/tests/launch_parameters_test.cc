// MathWorks launch-parameter emulation (gpucoder_patterns.md §4) and NDRange geometry.
#include <catch2/catch.hpp>

#include "MWLaunchParametersUtilities.hpp"
#include "launch_geometry.h"

namespace {
std::string str(const dim3& d) {
  return "(" + std::to_string(d.x) + "," + std::to_string(d.y) + "," + std::to_string(d.z) + ")";
}
}  // namespace

TEST_CASE("dim3 converts like CUDA's", "[dim3]") {
  dim3 a;
  dim3 b = 8160U;
  dim3 c(15U, 20U);
  CHECK(str(a) == "(1,1,1)");
  CHECK(str(b) == "(8160,1,1)");
  CHECK(str(c) == "(15,20,1)");
}

TEST_CASE("mwGetLaunchParameters1D", "[launch_parameters]") {
  struct Case {
    double n;
    unsigned max_threads, max_blocks;
    const char* grid;
    const char* block;
    bool valid;
  } cases[] = {
      {0.0, 1024U, 65535U, "(0,1,1)", "(0,1,1)", false},
      {-3.0, 1024U, 65535U, "(0,1,1)", "(0,1,1)", false},
      {1.0, 1024U, 65535U, "(1,1,1)", "(32,1,1)", true},
      {32.0, 1024U, 65535U, "(1,1,1)", "(32,1,1)", true},
      {33.0, 1024U, 65535U, "(1,1,1)", "(64,1,1)", true},
      {100.0, 1024U, 65535U, "(1,1,1)", "(128,1,1)", true},
      {512.0, 1024U, 65535U, "(1,1,1)", "(512,1,1)", true},
      {513.0, 1024U, 65535U, "(2,1,1)", "(512,1,1)", true},
      {4000.0, 1024U, 65535U, "(8,1,1)", "(512,1,1)", true},
      {1000000.0, 1024U, 65535U, "(1954,1,1)", "(512,1,1)", true},
      // beyond 512 x maxBlocks: maxThreadsPerBlock threads per block
      {512.0 * 65535.0, 1024U, 65535U, "(65535,1,1)", "(512,1,1)", true},
      {512.0 * 65535.0 + 1.0, 1024U, 65535U, "(32768,1,1)", "(1024,1,1)", true},
      {10000.0, 1000U, 4U, "(10,1,1)", "(1024,1,1)", true},  // 1000 rounded up to 1024
  };
  for (const Case& c : cases) {
    INFO("n = " << c.n << " maxThreads " << c.max_threads << " maxBlocks " << c.max_blocks);
    dim3 grid(7U, 7U, 7U), block(7U, 7U, 7U);
    const bool valid = mwGetLaunchParameters1D(c.n, &grid, &block, c.max_threads, c.max_blocks);
    CHECK(str(grid) == c.grid);
    CHECK(str(block) == c.block);
    CHECK(valid == c.valid);
  }
}

TEST_CASE("mwGetLaunchParameters2D and the older mwGetLaunchParameters", "[launch_parameters]") {
  dim3 grid, block;
  CHECK(mwGetLaunchParameters2D(1024.0, &grid, &block, 1024U, 65535U));
  CHECK(str(grid) == "(1,1,1)");
  CHECK(str(block) == "(32,32,1)");
  CHECK(mwGetLaunchParameters2D(1025.0, &grid, &block));
  CHECK(str(grid) == "(2,2,1)");
  CHECK(mwGetLaunchParameters2D(300.0 * 400.0, &grid, &block));
  CHECK(str(grid) == "(11,11,1)");  // ceil(sqrt(117.19)) = 11
  CHECK_FALSE(mwGetLaunchParameters2D(0.0, &grid, &block));
  CHECK(str(grid) == "(0,0,1)");
  CHECK(mwGetLaunchParameters(4000.0, &grid, &block, 65535ULL));
  CHECK(str(grid) == "(8,1,1)");
  CHECK(str(block) == "(512,1,1)");
  CHECK_FALSE(mwGetLaunchParameters(0.0, &grid, &block, 65535ULL));
}

TEST_CASE("mwApplyLaunchParameters + mwValidateLaunchParameters", "[launch_parameters]") {
  struct Case {
    double n;
    dim3 grid_hint, block_hint;
    const char* grid;
    const char* block;
    bool valid;
  } cases[] = {
      {4000.0, dim3(64U), dim3(512U), "(8,1,1)", "(512,1,1)", true},       // shrunk to what n needs
      {4000.0, dim3(4U), dim3(512U), "(4,1,1)", "(512,1,1)", true},        // fewer: grid-stride covers
      {0.0, dim3(64U), dim3(512U), "(0,1,1)", "(512,1,1)", false},          // nothing to do
      {10000.0, dim3(20U, 20U), dim3(32U, 32U), "(1,20,1)", "(32,32,1)", true},
      {1.0, dim3(1U), dim3(32U), "(1,1,1)", "(32,1,1)", true},
      {100.0, dim3(1U), dim3(2048U), "(1,1,1)", "(2048,1,1)", false},      // block too large
  };
  for (const Case& c : cases) {
    INFO("n = " << c.n << " hint " << str(c.grid_hint) << " x " << str(c.block_hint));
    dim3 grid, block;
    mwApplyLaunchParameters(c.n, c.grid_hint, c.block_hint, &grid, &block);
    CHECK(str(grid) == c.grid);
    CHECK(str(block) == c.block);
    CHECK(mwValidateLaunchParameters(grid, block) == c.valid);
  }
  CHECK_FALSE(mwValidateLaunchParameters(dim3(1U, 70000U), dim3(32U)));
  CHECK(mwValidateLaunchParameters(dim3(100000U), dim3(1024U)));
}

TEST_CASE("four-argument mwGetLaunchParameters1D of the newest output covers numIters", "[launch_parameters]") {
  struct Case {
    unsigned long long n;
    unsigned max_blocks;
    const char* grid;
    const char* block;
    bool valid;
  } cases[] = {
      {0ULL, 2147483647U, "(0,1,1)", "(0,1,1)", false},  // nothing to do: the launch is skipped
      {1ULL, 2147483647U, "(1,1,1)", "(32,1,1)", true},
      {33ULL, 2147483647U, "(1,1,1)", "(64,1,1)", true},
      {512ULL, 2147483647U, "(1,1,1)", "(512,1,1)", true},
      {4097ULL, 2147483647U, "(9,1,1)", "(512,1,1)", true},
      {4097ULL, 4U, "(4,1,1)", "(512,1,1)", true},  // capped: the grid-stride loop covers the rest
  };
  for (const Case& c : cases) {
    INFO("numIters = " << c.n << ", max blocks " << c.max_blocks);
    dim3 grid(7U, 7U, 7U), block(7U, 7U, 7U);
    mwGetLaunchParameters1D(c.n, &grid, &block, c.max_blocks);
    CHECK(str(grid) == c.grid);
    CHECK(str(block) == c.block);
    CHECK(mwValidateLaunchParameters(grid, block) == c.valid);
  }
}

TEST_CASE("pointer-form utilities of the launch-parameter runtime", "[launch_parameters]") {
  dim3 d(5U, 3U, 1U);
  CHECK(mwTotalThreads(&d) == 15.0);
  mwWrapToMultipleOf32(&d);  // 15 threads -> one warp's worth, 32 x 1 x 1
  CHECK(str(d) == "(32,1,1)");
  dim3 e(48U, 3U, 1U);       // 144 -> 160 = 32 x 5
  mwWrapToMultipleOf32(&e);
  CHECK(str(e) == "(32,5,1)");
  dim3 f(64U, 2U, 1U);       // already a multiple of 32: unchanged
  mwWrapToMultipleOf32(&f);
  CHECK(str(f) == "(64,2,1)");
  CHECK(mwRoundToMultipleOf32(33ULL) == 64ULL);
  CHECK(mwRoundToMultipleOf32(0ULL) == 0ULL);
  dim3 big(1024U, 2U, 1U);
  CHECK_FALSE(mwWithBlockSizeLimits(&big));
  CHECK(mwWithBlockSizeLimits(&f));
  mwResetDim3ToZeros(&f);
  CHECK_FALSE(mwValidDim3(&f));
  mwResetDim3(&f);
  CHECK(str(f) == "(1,1,1)");
}

TEST_CASE("five-argument mwGetLaunchParameters picks 1-D, 2-D or 3-D", "[launch_parameters]") {
  dim3 g, b;
  CHECK_FALSE(mwGetLaunchParameters(0.0, &g, &b, 1024ULL, 65535ULL));
  CHECK(str(g) == "(0,0,0)");
  CHECK(mwGetLaunchParameters(1000.0, &g, &b, 1024ULL, 65535ULL));
  CHECK(str(g) == "(2,1,1)");
  CHECK(str(b) == "(512,1,1)");
  // 1024 threads x 4 blocks = 4096: 5000 threads need the 2-D chooser (32x32 blocks).
  CHECK(mwGetLaunchParameters(5000.0, &g, &b, 1024ULL, 4ULL));
  CHECK(str(b) == "(32,32,1)");
  CHECK(str(g) == "(3,3,1)");
  // beyond 1024 x 4 x 4 = 16384: 3-D, n capped at 4096, ceil(cbrt(4)) = 2 per side
  CHECK(mwGetLaunchParameters(20000.0, &g, &b, 1024ULL, 4ULL));
  CHECK(str(g) == "(2,2,2)");
  CHECK(str(b) == "(32,32,1)");
}

TEST_CASE("pointer-form mwApplyLaunchParameters", "[launch_parameters]") {
  const dim3 hint_grid(4U, 1U, 1U), hint_block(100U, 1U, 1U);
  dim3 g, b;
  CHECK(mwApplyLaunchParameters(400.0, &hint_grid, &hint_block, &g, &b, 1024ULL, 65535ULL));
  CHECK(str(g) == "(4,1,1)");
  CHECK(str(b) == "(32,4,1)");  // 100 threads wrapped to 128 = 32 x 4
  const dim3 bad_block(0U, 1U, 1U);
  CHECK(mwApplyLaunchParameters(400.0, &hint_grid, &bad_block, &g, &b, 1024ULL, 65535ULL));
  CHECK(str(b) == "(416,1,1)");  // invalid hint: the default chooser (400 rounded up to 32s)
  CHECK_FALSE(mwApplyLaunchParameters(0.0, &hint_grid, &hint_block, &g, &b, 1024ULL, 65535ULL));
  CHECK(str(b) == "(0,0,0)");
}

TEST_CASE("NDRange from grid and block", "[launch_geometry]") {
  gc2cl::NdRange r;
  REQUIRE(gc2cl::make_ndrange(dim3(8U), dim3(512U), &r) == cudaSuccess);
  CHECK(r.work_dim == 1);
  CHECK(r.global[0] == 4096);
  CHECK(r.local[0] == 512);
  REQUIRE(gc2cl::make_ndrange(dim3(15U, 20U), dim3(32U, 32U), &r) == cudaSuccess);
  CHECK(r.work_dim == 2);
  CHECK(r.global[0] == 480);
  CHECK(r.global[1] == 640);
  CHECK(r.local[1] == 32);
  REQUIRE(gc2cl::make_ndrange(dim3(1U, 1U, 2U), dim3(4U, 1U, 1U), &r) == cudaSuccess);
  CHECK(r.work_dim == 3);
  REQUIRE(gc2cl::make_ndrange(dim3(1U), dim3(1U, 4U), &r) == cudaSuccess);
  CHECK(r.work_dim == 2);
  CHECK(gc2cl::make_ndrange(dim3(0U), dim3(32U), &r) == cudaErrorInvalidConfiguration);
  CHECK(gc2cl::make_ndrange(dim3(1U), dim3(32U, 0U), &r) == cudaErrorInvalidConfiguration);
}

TEST_CASE("splitting a launch over sub-devices", "[launch_geometry]") {
  gc2cl::NdRange r;
  REQUIRE(gc2cl::make_ndrange(dim3(8U), dim3(64U), &r) == cudaSuccess);
  gc2cl::Chunk c[4];
  gc2cl::split_dim0(r, 2, c);  // 8 groups: 4 each; offsets encode (chunk i + 2 * 8 groups) * 64
  CHECK(c[0].offset0 == 16 * 64);
  CHECK(c[0].global0 == 256);
  CHECK(c[1].offset0 == 17 * 64);
  CHECK(c[1].global0 == 256);
  gc2cl::split_dim0(r, 3, c);  // 8 groups over 3, not padded: 3, 3, 2
  CHECK(c[0].global0 == 192);
  CHECK(c[1].global0 == 192);
  CHECK(c[2].global0 == 128);
  CHECK(c[2].offset0 == (2 + 3 * 8) * 64);
  REQUIRE(gc2cl::make_ndrange(dim3(1U), dim3(32U), &r) == cudaSuccess);
  gc2cl::split_dim0(r, 4, c);  // one block: sub-device 0 runs it, the others get nothing
  CHECK(c[0].global0 == 32);
  CHECK(c[0].offset0 == 4 * 32);
  CHECK(c[1].global0 == 0);
  CHECK(c[3].global0 == 0);
  CHECK(gc2cl::chunks_fit_size_t(c, 4, 32));
  // A 32-bit device: (chunk + N * G) * block must stay below 2^32.
  REQUIRE(gc2cl::make_ndrange(dim3(1U << 20), dim3(1024U), &r) == cudaSuccess);
  gc2cl::split_dim0(r, 4, c);  // offsets reach (3 + 4 * 2^20) * 1024 > 2^32
  CHECK_FALSE(gc2cl::chunks_fit_size_t(c, 4, 32));
  CHECK(gc2cl::chunks_fit_size_t(c, 4, 64));
  REQUIRE(gc2cl::make_ndrange(dim3(1000U), dim3(512U), &r) == cudaSuccess);
  gc2cl::split_dim0(r, 4, c);
  CHECK(gc2cl::chunks_fit_size_t(c, 4, 32));
}
