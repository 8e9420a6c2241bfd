static __global__ void bad_kernel1(float *x)
{
  x[threadIdx.x] = 0.0F;
}

void bad(float *gpu_x)
{
  bad_kernel1<<<1U, 32U>>>(gpu_x,
