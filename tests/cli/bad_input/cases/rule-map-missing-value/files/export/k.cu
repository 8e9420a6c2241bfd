// threadIdx.w is no CUDA builtin, but the rule's hole matches any identifier.
static __global__ void k_kernel1(float *x)
{
  int i;
  i = threadIdx.w;
  x[i] = 0.0F;
}
