// Sequential CPU emulation of the CUDA runtime subset the Frenet export uses (test tooling only):
// kernels run block by block, thread by thread, on one host thread; device memory is host memory.
// Valid for kernels without barriers or shared memory, which is all the export has.
#pragma once

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#define __global__
#define __device__
#define __launch_bounds__(max_threads, min_blocks)

struct dim3 {
  unsigned int x, y, z;
  dim3(unsigned int vx = 1, unsigned int vy = 1, unsigned int vz = 1) : x(vx), y(vy), z(vz) {}
};
struct emu_uint3 {
  unsigned int x, y, z;
};

inline dim3 emu_grid_dim;
inline dim3 emu_block_dim;
inline emu_uint3 emu_block_idx;
inline emu_uint3 emu_thread_idx;
#define gridDim emu_grid_dim
#define blockDim emu_block_dim
#define blockIdx emu_block_idx
#define threadIdx emu_thread_idx

template <typename Body>
void emu_launch(dim3 grid, dim3 block, Body body)
{
  emu_grid_dim = grid;
  emu_block_dim = block;
  for (unsigned bz = 0; bz < grid.z; ++bz)
    for (unsigned by = 0; by < grid.y; ++by)
      for (unsigned bx = 0; bx < grid.x; ++bx)
        for (unsigned tz = 0; tz < block.z; ++tz)
          for (unsigned ty = 0; ty < block.y; ++ty)
            for (unsigned tx = 0; tx < block.x; ++tx) {
              emu_block_idx = emu_uint3{bx, by, bz};
              emu_thread_idx = emu_uint3{tx, ty, tz};
              body();
            }
}

enum cudaError_t { cudaSuccess = 0, cudaErrorMemoryAllocation = 2 };
enum cudaMemcpyKind {
  cudaMemcpyHostToHost = 0,
  cudaMemcpyHostToDevice = 1,
  cudaMemcpyDeviceToHost = 2,
  cudaMemcpyDeviceToDevice = 3
};
inline cudaError_t emu_last_error = cudaSuccess;

inline cudaError_t cudaGetLastError()
{
  const cudaError_t e = emu_last_error;
  emu_last_error = cudaSuccess;
  return e;
}
inline const char* cudaGetErrorName(cudaError_t e) { return e ? "cudaErrorMemoryAllocation" : "cudaSuccess"; }
inline const char* cudaGetErrorString(cudaError_t e) { return e ? "out of memory" : "no error"; }

template <typename T>
cudaError_t cudaMalloc(T** ptr, size_t bytes)
{
  *ptr = static_cast<T*>(std::malloc(bytes));
  if (!*ptr) emu_last_error = cudaErrorMemoryAllocation;
  return *ptr ? cudaSuccess : cudaErrorMemoryAllocation;
}
inline cudaError_t cudaFree(void* ptr)
{
  std::free(ptr);
  return cudaSuccess;
}
inline cudaError_t cudaMemcpy(void* dst, const void* src, size_t bytes, cudaMemcpyKind)
{
  std::memcpy(dst, src, bytes);
  return cudaSuccess;
}
