// A kernel that observes nothing of its launch but the global thread index and the grid stride
// (GPU Coder's grid-stride shape): over sub-devices the runtime may run it in narrower work-groups.
#include "gc2cl_device.h"

__kernel void square_index(__global real_T* out, const int32_T n) {
  for (ulong i = mwGetGlobalThreadIndex(); i < (ulong)n; i += mwGetTotalThreadsLaunched()) {
    out[i] = (real_T)i * (real_T)i;
  }
}
