// MWLaunchParametersUtilities.hpp (gc2cl host emulation): the grid/block choosers GPU Coder calls
// before a run-time-sized launch. Written from the behaviour in gpucoder_patterns.md §4, header-only.
#ifndef GC2CL_MW_LAUNCH_PARAMETERS_UTILITIES_HPP
#define GC2CL_MW_LAUNCH_PARAMETERS_UTILITIES_HPP

#include <cmath>

#include "opencl_helper.h"

namespace gc2cl {
namespace mw_detail {
// ceil(n / d) for n >= 0 as unsigned; 0 when d is 0; saturates at the largest unsigned value.
inline unsigned int ceil_div(double n, double d) {
  if (!(d > 0.0) || !(n > 0.0)) return 0U;
  const double q = std::ceil(n / d);
  return q >= 4294967295.0 ? 4294967295U : static_cast<unsigned int>(q);
}
inline bool all_positive(const dim3& grid, const dim3& block) {
  return grid.x > 0U && grid.y > 0U && grid.z > 0U && block.x > 0U && block.y > 0U && block.z > 0U;
}
}  // namespace mw_detail
}  // namespace gc2cl

// 1-D: block.x = n (n <= 512) else 512, or maxThreadsPerBlock when n > 512 * maxBlocksPerGridDim,
// rounded up to a multiple of 32; grid.x = ceil(n / block.x). Valid iff every dimension is > 0
// (n = 0 gives false, so the guarded launch is skipped).
inline bool mwGetLaunchParameters1D(double numberOfThreads, dim3* grid, dim3* block,
                                    unsigned int maxThreadsPerBlock,
                                    unsigned int maxBlocksPerGridDim) {
  *grid = dim3(1U, 1U, 1U);
  *block = dim3(1U, 1U, 1U);
  const double n = numberOfThreads > 0.0 ? std::ceil(numberOfThreads) : 0.0;
  double x = n <= 512.0 ? n : 512.0;
  if (n > 512.0 * static_cast<double>(maxBlocksPerGridDim)) x = static_cast<double>(maxThreadsPerBlock);
  x = std::ceil(x / 32.0) * 32.0;
  block->x = static_cast<unsigned int>(x);
  grid->x = gc2cl::mw_detail::ceil_div(n, x);
  return gc2cl::mw_detail::all_positive(*grid, *block);
}

// 2-D: block 32x32x1; grid.x = grid.y = ceil(sqrt(n / 1024)).
inline bool mwGetLaunchParameters2D(double numberOfThreads, dim3* grid, dim3* block,
                                    unsigned int /*maxThreadsPerBlock*/ = 1024U,
                                    unsigned int /*maxBlocksPerGridDim*/ = 65535U) {
  *grid = dim3(1U, 1U, 1U);
  *block = dim3(32U, 32U, 1U);
  const double n = numberOfThreads > 0.0 ? numberOfThreads : 0.0;
  const double side = std::ceil(std::sqrt(n / 1024.0));
  const unsigned int g = side >= 4294967295.0 ? 4294967295U : static_cast<unsigned int>(side);
  grid->x = g;
  grid->y = g;
  return gc2cl::mw_detail::all_positive(*grid, *block);
}

// Older output: one bound on the blocks per grid dimension; the 1-D chooser with 1024 threads max.
inline bool mwGetLaunchParameters(double numberOfThreads, dim3* grid, dim3* block,
                                  unsigned long long maxBlocksPerGrid) {
  const unsigned int max_blocks =
      maxBlocksPerGrid > 4294967295ULL ? 4294967295U : static_cast<unsigned int>(maxBlocksPerGrid);
  return mwGetLaunchParameters1D(numberOfThreads, grid, block, 1024U, max_blocks);
}

// Newer output: start from the generator's hints and shrink grid.x so that the launch does not
// exceed what numIters needs (grid-stride loops make any covering grid correct). numIters <= 0
// leaves grid.x = 0, which mwValidateLaunchParameters rejects.
inline void mwApplyLaunchParameters(double numIters, dim3 gridHint, dim3 blockHint, dim3* grid,
                                    dim3* block) {
  *block = blockHint;
  *grid = gridHint;
  const double threads_per_block =
      static_cast<double>(blockHint.x) * static_cast<double>(blockHint.y) * blockHint.z;
  const double other_blocks = static_cast<double>(gridHint.y) * static_cast<double>(gridHint.z);
  const unsigned int needed_x =
      gc2cl::mw_detail::ceil_div(gc2cl::mw_detail::ceil_div(numIters, threads_per_block), other_blocks);
  if (needed_x < grid->x) grid->x = needed_x;
}

// True when every dimension is > 0, the block has at most 1024 threads and grid.y/z <= 65535 (the
// limits GPU Coder generates for).
inline bool mwValidateLaunchParameters(dim3 grid, dim3 block) {
  if (!gc2cl::mw_detail::all_positive(grid, block)) return false;
  const unsigned long long threads =
      static_cast<unsigned long long>(block.x) * block.y * static_cast<unsigned long long>(block.z);
  return threads <= 1024ULL && block.z <= 64U && grid.y <= 65535U && grid.z <= 65535U;
}

#endif  // GC2CL_MW_LAUNCH_PARAMETERS_UTILITIES_HPP
