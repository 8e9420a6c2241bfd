// Kernel for the overhead benchmark: small enough that launch and copy costs dominate.
#include "gc2cl_device.h"

__kernel void axpy(__global real_T* y, __global const real_T* x, const real_T a, const int32_T n) {
  const uint64_T i = mwGetGlobalThreadIndex();
  if (i < (uint64_T)n) y[i] = a * x[i] + y[i];
}
