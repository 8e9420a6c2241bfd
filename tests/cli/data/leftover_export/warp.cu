static __global__ __launch_bounds__(32, 1) void warp_kernel1(unsigned int *out)
{
  out[0] = warpSize + __shfl_down(out[1], 1);
}
