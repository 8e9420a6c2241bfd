static __global__ void bom_kernel(float *x)
{
  x[threadIdx.x] = 0;
}
