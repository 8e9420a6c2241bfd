// Runs the translated closure(): kernel 1 writes through a struct renamed by a TU typedef
// (typedef sHASH struct_T) that nests an emxArray struct, kernel 2 reads a bus struct forward-
// declared in a chart header and sized by that header's macro, with rt_defines.h constants.
// Checked against the same arithmetic on the host. Exit 77 without OpenCL.
#include <cmath>
#include <cstdio>

#include "closure.h"
#include "opencl_helper.h"
#include "rt_defines.h"

int main() {
  if (gc2cl::initialize() != cudaSuccess) {
    std::printf("no OpenCL device: skipped\n");
    return 77;
  }
  real32_T responses[32];
  chart_Bus_Pose pose;
  for (int j = 0; j < CHART_NUM_JOINTS; ++j) pose.Position[j] = 0.25 * j - 0.6;
  pose.Stamp = 17.5;
  real_T angles[7];
  const real_T scale = 1.75;
  closure(scale, responses, &pose, angles);
  int bad = 0;
  for (int k = 0; k < 32; ++k) {
    const real32_T want = static_cast<real32_T>(scale) * static_cast<real32_T>(k) * RT_PIF;
    if (responses[k] != want) ++bad;
  }
  for (int j = 0; j < CHART_NUM_JOINTS; ++j) {
    const real_T want = pose.Position[j] * RT_HALF_PI + pose.Stamp / RT_LN_10;
    if (std::fabs(angles[j] - want) > 1e-15 * std::fabs(want)) ++bad;
  }
  // cudaGetLastError clears the error: read it once.
  const cudaError_t last = cudaGetLastError();
  std::printf("closure: %d of 39 wrong (last error: %s)\n", bad, cudaGetErrorName(last));
  return bad == 0 && last == cudaSuccess ? 0 : 1;
}
