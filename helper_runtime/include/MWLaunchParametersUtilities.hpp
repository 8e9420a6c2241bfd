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

// Newest output (R2023b+): `void mwGetLaunchParameters1D(numIters, &grid, &block, maxBlocksPerGrid)`
// followed by mwValidateLaunchParameters(grid, block). Its kernels are grid-stride loops, so any
// covering grid is correct: blocks of up to 512 threads (a multiple of 32), grid.x = the blocks
// numIters needs, at most maxBlocksPerGrid. numIters = 0 leaves grid.x = block.x = 0, which
// mwValidateLaunchParameters rejects.
inline void mwGetLaunchParameters1D(unsigned long long numIters, dim3* grid, dim3* block,
                                    unsigned int maxBlocksPerGrid) {
  const unsigned long long threads = numIters >= 512ULL ? 512ULL : (numIters + 31ULL) / 32ULL * 32ULL;
  const unsigned long long blocks = threads == 0ULL ? 0ULL : (numIters + threads - 1ULL) / threads;
  *block = dim3(static_cast<unsigned int>(threads), 1U, 1U);
  *grid = dim3(static_cast<unsigned int>(blocks < maxBlocksPerGrid ? blocks : maxBlocksPerGrid), 1U, 1U);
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

// The pointer-based utilities of MathWorks' launch-parameter runtime (R2019b+ exports ship it as
// MWLaunchParametersUtilities.cu/.h). Behaviour written from their documented contracts.
#ifndef MW_LAUNCH_UNSIGNED_TYPE
#define MW_LAUNCH_UNSIGNED_TYPE unsigned long long
#endif
#ifndef MW_HOST_DEVICE
#define MW_HOST_DEVICE
#endif
#ifndef MW_STATIC_HOST_DEVICE_INLINE
#define MW_STATIC_HOST_DEVICE_INLINE static inline
#endif

inline double mwTotalThreads(const dim3* d) {
  return static_cast<double>(d->x) * static_cast<double>(d->y) * static_cast<double>(d->z);
}
inline bool mwValidDim3(const dim3* d) { return d->x > 0U && d->y > 0U && d->z > 0U; }
inline void mwResetDim3(dim3* d) { *d = dim3(1U, 1U, 1U); }
inline void mwResetDim3ToZeros(dim3* d) { d->x = 0U; d->y = 0U; d->z = 0U; }
inline MW_LAUNCH_UNSIGNED_TYPE mwRoundToMultipleOf32(MW_LAUNCH_UNSIGNED_TYPE v) {
  return (v + 31ULL) / 32ULL * 32ULL;
}
// A block whose thread count is not a multiple of 32 becomes 32 x ceil(total / 32) x 1.
inline void mwWrapToMultipleOf32(dim3* d) {
  const auto total = static_cast<MW_LAUNCH_UNSIGNED_TYPE>(mwTotalThreads(d));
  if (total % 32ULL == 0ULL) return;
  *d = dim3(32U, static_cast<unsigned int>(mwRoundToMultipleOf32(total) / 32ULL), 1U);
}
inline bool mwWithBlockSizeLimits(const dim3* d) { return mwTotalThreads(d) <= 1024.0; }

// 3-D: 32x32x1 blocks, a cubic grid of ceil(cbrt(n / 1024)) per side, n capped at
// maxThreadsPerBlock * maxBlocksPerGridDim.
inline bool mwGetLaunchParameters3D(double numberOfThreads, dim3* grid, dim3* block,
                                    MW_LAUNCH_UNSIGNED_TYPE maxThreadsPerBlock,
                                    MW_LAUNCH_UNSIGNED_TYPE maxBlocksPerGridDim) {
  const double cap = static_cast<double>(maxThreadsPerBlock) * static_cast<double>(maxBlocksPerGridDim);
  const double n = numberOfThreads < cap ? numberOfThreads : cap;
  *block = dim3(32U, 32U, 1U);
  const double side = n > 0.0 ? std::ceil(std::cbrt(n / 1024.0)) : 0.0;
  const unsigned int g = side >= 4294967295.0 ? 4294967295U : static_cast<unsigned int>(side);
  *grid = dim3(g, g, g);
  return mwValidDim3(block) && mwValidDim3(grid);
}

// The five-argument chooser: nothing to do -> all zeros and false; 1-D below
// maxThreadsPerBlock * maxBlocksPerGridDim threads, 2-D up to maxThreadsPerBlock * maxBlocks^2,
// 3-D beyond.
inline bool mwGetLaunchParameters(double numberOfThreads, dim3* grid, dim3* block,
                                  MW_LAUNCH_UNSIGNED_TYPE maxThreadsPerBlock,
                                  MW_LAUNCH_UNSIGNED_TYPE maxBlocksPerGridDim) {
  if (!(numberOfThreads > 0.0)) {
    mwResetDim3ToZeros(grid);
    mwResetDim3ToZeros(block);
    return false;
  }
  const double t = static_cast<double>(maxThreadsPerBlock);
  const double b = static_cast<double>(maxBlocksPerGridDim);
  const auto clamp = [](MW_LAUNCH_UNSIGNED_TYPE v) {
    return v > 4294967295ULL ? 4294967295U : static_cast<unsigned int>(v);
  };
  if (numberOfThreads < t * b) {
    return mwGetLaunchParameters1D(numberOfThreads, grid, block, clamp(maxThreadsPerBlock),
                                   clamp(maxBlocksPerGridDim));
  }
  if (numberOfThreads <= t * b * b) return mwGetLaunchParameters2D(numberOfThreads, grid, block);
  return mwGetLaunchParameters3D(numberOfThreads, grid, block, maxThreadsPerBlock, maxBlocksPerGridDim);
}

// The pointer form: the generator's grid/block when both are valid and the block within 1024
// threads (the block wrapped to a multiple of 32), else the default chooser.
inline bool mwApplyLaunchParameters(double numberOfThreads, const dim3* ingrid, const dim3* inblock,
                                    dim3* outgrid, dim3* outblock,
                                    MW_LAUNCH_UNSIGNED_TYPE maxThreadsPerBlock,
                                    MW_LAUNCH_UNSIGNED_TYPE maxBlocksPerGridDim) {
  if (!(numberOfThreads > 0.0)) {
    mwResetDim3ToZeros(outgrid);
    mwResetDim3ToZeros(outblock);
    return false;
  }
  if (!mwValidDim3(ingrid) || !mwValidDim3(inblock) || !mwWithBlockSizeLimits(inblock)) {
    return mwGetLaunchParameters(numberOfThreads, outgrid, outblock, maxThreadsPerBlock,
                                 maxBlocksPerGridDim);
  }
  *outgrid = *ingrid;
  *outblock = *inblock;
  mwWrapToMultipleOf32(outblock);
  return true;
}

#endif  // GC2CL_MW_LAUNCH_PARAMETERS_UTILITIES_HPP
