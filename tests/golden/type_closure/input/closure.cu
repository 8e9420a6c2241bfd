//
// File: closure.cu
//
// GPU Coder version                    : 21.1
//

// Include Files
#include "closure.h"
#include "chart_types.h"
#include "rt_defines.h"
#include "MWCudaDimUtility.hpp"

// Type Definitions
#ifndef struct_emxArray_real32_T_4x8
#define struct_emxArray_real32_T_4x8

struct emxArray_real32_T_4x8
{
  real32_T data[32];
  int32_T size[2];
};

#endif                                 // struct_emxArray_real32_T_4x8

#ifndef struct_sK3lq8mT2vZ4aXp9Rw0nHbE
#define struct_sK3lq8mT2vZ4aXp9Rw0nHbE

struct sK3lq8mT2vZ4aXp9Rw0nHbE
{
  real_T scale;
  emxArray_real32_T_4x8 responses;
};

#endif                                 // struct_sK3lq8mT2vZ4aXp9Rw0nHbE

typedef sK3lq8mT2vZ4aXp9Rw0nHbE struct_T;

// Function Declarations
static __global__ void closure_kernel1(struct_T *map);
static __global__ void closure_kernel2(const chart_Bus_Pose *pose, real_T
  angles[7]);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                struct_T *map
// Return Type  : void
//
static __global__ __launch_bounds__(32, 1) void closure_kernel1(struct_T *map)
{
  int32_T k;
  k = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (k < 32) {
    map->responses.data[k] = static_cast<real32_T>(map->scale) *
      static_cast<real32_T>(k) * RT_PIF;
    if (k == 0) {
      map->responses.size[0] = 4;
      map->responses.size[1] = 8;
    }
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const chart_Bus_Pose *pose
//                real_T angles[7]
// Return Type  : void
//
static __global__ __launch_bounds__(32, 1) void closure_kernel2(const
  chart_Bus_Pose *pose, real_T angles[7])
{
  int32_T j;
  j = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (j < CHART_NUM_JOINTS) {
    angles[j] = pose->Position[j] * RT_HALF_PI + pose->Stamp / RT_LN_10;
  }
}

//
// Arguments    : real_T scale
//                real32_T responses[32]
//                const chart_Bus_Pose *pose
//                real_T angles[7]
// Return Type  : void
//
void closure(real_T scale, real32_T responses[32], const chart_Bus_Pose *pose,
             real_T angles[7])
{
  struct_T map;
  struct_T *gpu_map;
  chart_Bus_Pose *gpu_pose;
  real_T (*gpu_angles)[7];
  cudaMalloc(&gpu_angles, 56ULL);
  cudaMalloc(&gpu_pose, 64ULL);
  cudaMalloc(&gpu_map, sizeof(struct_T));
  map.scale = scale;
  cudaMemcpy(gpu_map, &map, sizeof(struct_T), cudaMemcpyHostToDevice);
  closure_kernel1<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(gpu_map);
  cudaMemcpy(&map, gpu_map, sizeof(struct_T), cudaMemcpyDeviceToHost);
  for (int32_T i = 0; i < 32; i++) {
    responses[i] = map.responses.data[i];
  }

  cudaMemcpy(gpu_pose, pose, 64ULL, cudaMemcpyHostToDevice);
  closure_kernel2<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(gpu_pose, *gpu_angles);
  cudaMemcpy(&angles[0], *gpu_angles, 56ULL, cudaMemcpyDeviceToHost);
  cudaFree(gpu_map);
  cudaFree(gpu_pose);
  cudaFree(*gpu_angles);
}
