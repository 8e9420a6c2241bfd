// Stand-in for a MathWorks deep-learning layer's kernels (written for this test): a library gc2cl
// does not map, so its kernel is reported, not translated, and not left out of the report.
__global__ void fusedConvReLU(float *out, const float *in, int n)
{
  int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) {
    out[i] = in[i] > 0.0F ? in[i] : 0.0F;
  }
}
