static __global__ void bad_kernel1(float *x)
{
  x[threadIdx.x] = 0.0F;
}
  /* this comment never ends
void f(void) { }
