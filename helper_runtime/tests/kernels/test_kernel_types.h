// Types shared by the host tests (C++) and test_kernels.cl (OpenCL C): identical layout on both.
#ifndef GC2CL_TEST_KERNEL_TYPES_H
#define GC2CL_TEST_KERNEL_TYPES_H
typedef struct {
  double a;
  int n;
  unsigned char flag;
} packed_axpy_args;
#endif
