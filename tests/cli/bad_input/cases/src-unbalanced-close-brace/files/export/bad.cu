static __global__ void bad_kernel1(float *x)
{
  x[threadIdx.x] = 0.0F;
}
}
void g(void) { }
