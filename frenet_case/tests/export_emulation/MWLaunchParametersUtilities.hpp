// CPU-emulation version of MathWorks' MWLaunchParametersUtilities.hpp (same code as the nvcc
// stand-in). Behaviour per gpucoder_patterns.md §4.
#ifndef FRENET_NVCC_STUB_MWLAUNCHPARAMETERSUTILITIES_HPP
#define FRENET_NVCC_STUB_MWLAUNCHPARAMETERSUTILITIES_HPP

#include <cmath>
#include "cuda_emulation.h"

inline bool mwGetLaunchParameters1D(double n, dim3 *grid, dim3 *block,
                                    unsigned int maxThreadsPerBlock,
                                    unsigned int maxBlocksPerGridDim)
{
  *grid = dim3(1U, 1U, 1U);
  *block = dim3(1U, 1U, 1U);
  if (!(n > 0.0)) {
    return false;
  }
  double x = n <= 512.0 ? n : 512.0;
  if (n > 512.0 * static_cast<double>(maxBlocksPerGridDim)) {
    x = static_cast<double>(maxThreadsPerBlock);
  }
  unsigned int threads = static_cast<unsigned int>(std::ceil(x / 32.0)) * 32U;
  block->x = threads;
  grid->x = static_cast<unsigned int>(std::ceil(n / static_cast<double>(threads)));
  return grid->x > 0U && block->x > 0U;
}

#endif
