static __global__ void bad_kernel1(float *x)
{
  if (x) {
    x[threadIdx.x] = 0.0F;
}
