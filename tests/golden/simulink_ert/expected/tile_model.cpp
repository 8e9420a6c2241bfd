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
#include "opencl_helper.h"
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
static const gc2cl::ProgramRef gc2cl_program{"tile_model.cl", nullptr};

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

/* gc2cl: kernel tile_model_kernel1 moved to tile_model.cl */

/* gc2cl: kernel tile_model_sumKernel moved to tile_model.cl */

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
    gc2cl::launch(gc2cl_program, "tile_model_kernel1", grid, block,
        {gc2cl::global_arg((gpu_u).data), gc2cl::scalar_arg<int32_T>(n),
        gc2cl::global_arg((gpu_y).data), gc2cl::global_arg((gpu_idx).data)});
  }

  // The first 256 outputs, 64 four-element sums (zero beyond n).
  cudaMemset(*gpu_tile, 0, 1024ULL);
  cudaMemcpy(*gpu_tile, gpu_y.data, static_cast<uint64_T>(n < 256 ? n : 256) *
             sizeof(real32_T), cudaMemcpyDeviceToDevice);
  gc2cl::launch(gc2cl_program, "tile_model_sumKernel", dim3(1U, 1U, 1U), dim3(64U, 1U, 1U),
      {gc2cl::global_arg(*gpu_tile), gc2cl::global_arg(*gpu_sums)});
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
