//
// File: tile_model.cu
//
// Code generated for Simulink model 'tile_model'.
//
// Simulink Coder version         : 25.2 (R2025b) 28-Jul-2025
//
// Target selection: ert.tlc
// Embedded hardware selection: ARM Compatible->ARM 64-bit (LP64)
//
extern "C"
{

#include "rtwtypes.h"

}

#include "tile_model.h"
#include "tile_model_types.h"
#include <stdlib.h>
#include <string.h>
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"

static void tile_mod_emxEnsureCapacity_real32_T(emxArray_real32_T_tile_model_T
  *emxArray, int32_T oldNumel);
static void tile_mode_emxEnsureCapacity_int32_T(emxArray_int32_T_tile_mod_T
  *emxArray, int32_T oldNumel);
static __global__ void tile_model_kernel1(const emxArray_real32_T_tile_model_T
  u, const int32_T n, emxArray_real32_T_tile_model_T y,
  emxArray_int32_T_tile_mod_T idx);
static __global__ void tile_model_sumKernel(const real32_T *in, real32_T *out);

static void tile_mod_emxEnsureCapacity_real32_T(emxArray_real32_T_tile_model_T
  *emxArray, int32_T oldNumel)
{
  int32_T i;
  int32_T newNumel;
  void *newData;
  if (oldNumel < 0) {
    oldNumel = 0;
  }

  newNumel = 1;
  for (i = 0; i < emxArray->numDimensions; i++) {
    newNumel *= emxArray->size[i];
  }

  if (newNumel > emxArray->allocatedSize) {
    i = emxArray->allocatedSize;
    if (i < 16) {
      i = 16;
    }

    while (i < newNumel) {
      i <<= 1;
    }

    newData = calloc(static_cast<uint32_T>(i), sizeof(real32_T));
    if (emxArray->data != nullptr) {
      memcpy(newData, emxArray->data, sizeof(real32_T) * static_cast<uint32_T>
             (oldNumel));
      if (emxArray->canFreeData) {
        free(emxArray->data);
      }
    }

    emxArray->data = static_cast<real32_T *>(newData);
    emxArray->allocatedSize = i;
    emxArray->canFreeData = true;
  }
}

static void tile_mode_emxEnsureCapacity_int32_T(emxArray_int32_T_tile_mod_T
  *emxArray, int32_T oldNumel)
{
  int32_T i;
  int32_T newNumel;
  void *newData;
  if (oldNumel < 0) {
    oldNumel = 0;
  }

  newNumel = 1;
  for (i = 0; i < emxArray->numDimensions; i++) {
    newNumel *= emxArray->size[i];
  }

  if (newNumel > emxArray->allocatedSize) {
    i = emxArray->allocatedSize;
    if (i < 16) {
      i = 16;
    }

    while (i < newNumel) {
      i <<= 1;
    }

    newData = calloc(static_cast<uint32_T>(i), sizeof(int32_T));
    if (emxArray->data != nullptr) {
      memcpy(newData, emxArray->data, sizeof(int32_T) * static_cast<uint32_T>
             (oldNumel));
      if (emxArray->canFreeData) {
        free(emxArray->data);
      }
    }

    emxArray->data = static_cast<int32_T *>(newData);
    emxArray->allocatedSize = i;
    emxArray->canFreeData = true;
  }
}

// The model's emxArrays cross the kernel boundary by value (R2025b ERT).
static __global__ __launch_bounds__(1024, 1) void tile_model_kernel1(const
  emxArray_real32_T_tile_model_T u, const int32_T n,
  emxArray_real32_T_tile_model_T y, emxArray_int32_T_tile_mod_T idx)
{
  uint64_T gStride;
  uint64_T gThreadId;
  uint64_T loopEnd;
  gThreadId = mwGetGlobalThreadIndex();
  gStride = mwGetTotalThreadsLaunched();
  loopEnd = static_cast<uint64_T>(n - 1);
  for (uint64_T k = gThreadId; k <= loopEnd; k += gStride) {
    y.data[static_cast<int32_T>(k)] = 2.0F * u.data[static_cast<int32_T>(k)] +
      1.0F;
    idx.data[static_cast<int32_T>(k)] = static_cast<int32_T>(k) + 1;
  }
}

// A tiled kernel of the deep-learning style: pointer locals into the __shared__ tile, read as
// float4 through a cast.
static __global__ __launch_bounds__(64, 1) void tile_model_sumKernel(const
  real32_T *in, real32_T *out)
{
  __shared__ real32_T sharedMemoryA[256];
  float4 regA;
  int32_T workItemIdx;
  int32_T workGroupIdx;
  real32_T *sharedMemoryAPtr;
  real32_T *rowPtr;
  workItemIdx = static_cast<int32_T>(mwGetThreadIndexWithinBlock());
  workGroupIdx = static_cast<int32_T>(mwGetBlockIndex());
  sharedMemoryAPtr = (real32_T *)sharedMemoryA;
  for (int32_T j = 0; j < 4; j++) {
    sharedMemoryAPtr[workItemIdx + (j << 6)] = in[((workGroupIdx << 8) +
      workItemIdx) + (j << 6)];
  }

  __syncthreads();
  rowPtr = sharedMemoryAPtr + (workItemIdx << 2);
  regA = *(float4 *)&rowPtr[0];
  out[(workGroupIdx << 6) + workItemIdx] = ((regA.x + regA.y) + regA.z) + regA.w;
}

void tile_model(const emxArray_real32_T_tile_model_T *u,
                emxArray_real32_T_tile_model_T *y, emxArray_int32_T_tile_mod_T
                *idx, real32_T sums[64])
{
  emxArray_int32_T_tile_mod_T gpu_idx;
  emxArray_real32_T_tile_model_T gpu_u;
  emxArray_real32_T_tile_model_T gpu_y;
  dim3 block;
  dim3 grid;
  real32_T (*gpu_sums)[64];
  real32_T (*gpu_tile)[256];
  int32_T i;
  int32_T n;
  boolean_T validLaunchParams;
  n = u->size[0];
  i = y->size[0];
  y->size[0] = n;
  tile_mod_emxEnsureCapacity_real32_T(y, i);
  i = idx->size[0];
  idx->size[0] = n;
  tile_mode_emxEnsureCapacity_int32_T(idx, i);
  gpu_u = *u;
  gpu_y = *y;
  gpu_idx = *idx;
  cudaMalloc(&gpu_u.data, static_cast<uint64_T>(n > 0 ? n : 1) * sizeof(real32_T));
  cudaMalloc(&gpu_y.data, static_cast<uint64_T>(n > 0 ? n : 1) * sizeof(real32_T));
  cudaMalloc(&gpu_idx.data, static_cast<uint64_T>(n > 0 ? n : 1) * sizeof(int32_T));
  cudaMalloc(&gpu_sums, 256ULL);
  cudaMalloc(&gpu_tile, 1024ULL);
  cudaMemcpy(gpu_u.data, u->data, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyHostToDevice);
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(n), &grid,
    &block, 1024U, 65535U);
  if (validLaunchParams) {
    tile_model_kernel1<<<grid, block>>>(gpu_u, n, gpu_y, gpu_idx);
  }

  // The first 256 outputs, 64 four-element sums (zero beyond n).
  cudaMemset(*gpu_tile, 0, 1024ULL);
  cudaMemcpy(*gpu_tile, gpu_y.data, static_cast<uint64_T>(n < 256 ? n : 256) *
             sizeof(real32_T), cudaMemcpyDeviceToDevice);
  tile_model_sumKernel<<<dim3(1U, 1U, 1U), dim3(64U, 1U, 1U)>>>(*gpu_tile,
    *gpu_sums);
  cudaMemcpy(y->data, gpu_y.data, static_cast<uint64_T>(n) * sizeof(real32_T),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(idx->data, gpu_idx.data, static_cast<uint64_T>(n) * sizeof(int32_T),
             cudaMemcpyDeviceToHost);
  cudaMemcpy(&sums[0], *gpu_sums, 256ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_u.data);
  cudaFree(gpu_y.data);
  cudaFree(gpu_idx.data);
  cudaFree(*gpu_sums);
  cudaFree(*gpu_tile);
}
