// Tiny kernels the helper_runtime tests launch. test_kernel_types.h is found through the -I of
// this file's own folder; gc2cl_device.h through the runtime's device -I.
#include "gc2cl_device.h"
#include "test_kernel_types.h"

__kernel void scale(__global real_T* x, const real_T a, const int32_T n) {
  const uint64_T i = mwGetGlobalThreadIndex();
  if (i < (uint64_T)n) x[i] *= a;
}

__kernel void grid_stride_add(__global const real_T* a, __global const real_T* b, __global real_T* c,
                              const int32_T n) {
  for (uint64_T i = mwGetGlobalThreadIndex(); i < (uint64_T)n; i += mwGetTotalThreadsLaunched()) {
    c[i] = a[i] + b[i];
  }
}

__kernel void index2d(__global int32_T* out, const int32_T width, const int32_T height) {
  const int32_T x = mwGetGlobalThreadIndexInXDimension();
  const int32_T y = mwGetGlobalThreadIndexInYDimension();
  if (x < width && y < height) out[y * width + x] = y * 1000 + x;
}

/* One record per work-item, stored at its linear global index. */
__kernel void ids(__global uint64_T* global_index, __global int32_T* block_index, __global int32_T* thread_index,
                  __global uint64_T* total, __global int32_T* per_block, __global int32_T* blocks,
                  __global uchar* last) {
  const uint64_T g = mwGetGlobalThreadIndex();
  global_index[g] = g;
  block_index[g] = mwGetBlockIndex();
  thread_index[g] = mwGetThreadIndexWithinBlock();
  total[g] = mwGetTotalThreadsLaunched();
  per_block[g] = mwGetThreadsPerBlock();
  blocks[g] = mwGetBlocksPerGrid();
  last[g] = (uchar)mwIsLastBlock();
}

/* Which chunk (sub-device) of a launch spread over sub-devices ran each block, and the grid it saw. */
__kernel void placement(__global int32_T* chunk_of_block, __global int32_T* grid_seen) {
  if (get_local_id(0) == 0) {
    chunk_of_block[gc2cl_group_id(0)] = (int32_T)gc2cl_chunk_index();
    grid_seen[gc2cl_group_id(0)] = mwGetBlocksPerGrid() * 10 + mwIsLastBlock();
  }
}

__kernel void packed_axpy(__global const real_T* x, __global const packed_axpy_args* gc2cl_args,
                          __global real_T* y) {
  const packed_axpy_args args = *gc2cl_args;
  const uint64_T i = mwGetGlobalThreadIndex();
  if (i < (uint64_T)args.n && args.flag) y[i] = args.a * x[i] + y[i];
}

__kernel void lookup(__constant real32_T* table, __global real32_T* out, const int32_T n) {
  const uint64_T i = mwGetGlobalThreadIndex();
  if (i < (uint64_T)n) out[i] = table[i % 4] * 2.0f;
}

__kernel void count(__global uint64_T* counter, const int32_T n) {
  if (mwGetGlobalThreadIndex() < (uint64_T)n) gpu_uint64_atomicAdd(counter, 1UL);
}

__kernel void busy(__global real_T* x, const int32_T iterations) {
  const uint64_T i = mwGetGlobalThreadIndex();
  real_T v = x[i];
  for (int32_T k = 0; k < iterations; ++k) v = v * 0.999999 + 1e-6;
  x[i] = v;
}

__kernel void bytes(__global uchar* out, const boolean_T flag, const int8_T s8, const uint16_T u16,
                    const int64_T i64, const real32_T f) {
  out[0] = flag;
  out[1] = (uchar)s8;
  out[2] = (uchar)(u16 >> 8);
  out[3] = (uchar)(i64 >> 32);
  out[4] = (uchar)(f * 10.0f);
}
