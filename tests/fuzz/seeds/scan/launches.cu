void f(float *gpu_x, int n)
{
  k_kernel1<<< /* grid */ dim3(1U, 2U),
    /* block ) */ 32U >>>(gpu_x /* ) */, n, "a,b", ',');
  k2<<<1, 1>>>(
