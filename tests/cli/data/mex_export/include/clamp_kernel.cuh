// A kernel defined in a header (written for this test): gc2cl translates kernels from the .cu
// files that define them, so this one is reported, with its file and line.
#pragma once
static __global__ void clamp_kernel(double *x, int n)
{
  int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n && x[i] > 1.0) {
    x[i] = 1.0;
  }
}
