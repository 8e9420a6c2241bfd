static __global__ void k(float *x)
{
  /* never closed
  x[0] = 1;
}
