//
// File: chart.cu
//
// Code generated for Simulink model 'chart' (S-function, GPU Coder 1.0 style)
//

// Include Files
#include "rtwtypes.h"

// Type Definitions
typedef struct {
  real_T (*c1_gpu_u)[100];
  real_T *c1_gpu_y;
} SFc1_chartInstanceStruct;

typedef struct {
  struct {
    real_T (*gpu_w)[100];
    real_T w[100];
  } f0;
} chartStackData;

// Function Declarations
static __host__ __device__ real_T c1_sq(real_T x);

static __global__ void c1_eML_blk_kernel_kernel1(const real_T *u, real_T y[],
  real_T *w);

// Function Definitions
//
// Arguments    : real_T x
// Return Type  : real_T
//
static __host__ __device__ real_T c1_sq(real_T x)
{
  return x * x;
}

//
// Arguments    : uint3 blockArg
//                uint3 gridArg
//                const real_T *u
//                real_T y[]
//                real_T *w
// Return Type  : void
//
static __global__ __launch_bounds__(128, 1) void c1_eML_blk_kernel_kernel1(const
  real_T *u, real_T y[], real_T *w)
{
  uint32_T threadId;
  threadId = ((((gridDim.x * gridDim.y * blockIdx.z + gridDim.x * blockIdx.y) +
                blockIdx.x) * (blockDim.x * blockDim.y * blockDim.z) +
               threadIdx.z * blockDim.x * blockDim.y) + threadIdx.y * blockDim.x)
    + threadIdx.x;
  if (!(static_cast<int32_T>(threadId) >= 100)) {
    atomicAdd((int32_T *)&w[0], 0);
    y[0] += c1_sq(u[threadId]);
  }
}

//
// Arguments    : SFc1_chartInstanceStruct *chartInstance
//                chartStackData *SD
// Return Type  : void
//
void c1_chart_step(SFc1_chartInstanceStruct *chartInstance, chartStackData *SD)
{
  real_T host_check;
  host_check = c1_sq(2.0);
  (void)host_check;
  c1_eML_blk_kernel_kernel1<<<dim3(1U, 1U, 1U), dim3(128U, 1U, 1U)>>>
    (*chartInstance->c1_gpu_u, chartInstance->c1_gpu_y, *SD->f0.gpu_w);
}
