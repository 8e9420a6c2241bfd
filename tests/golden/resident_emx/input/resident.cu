//
// File: resident.cu
//
// GPU Coder version                    : 1.4
//

// Include Files
#include "resident.h"
#include "MWCudaDimUtility.h"
#include "MWLaunchParametersUtilities.h"

// Function Declarations
static __global__ void resident_kernel1(const emxArray_real_T *x, real_T scale,
  emxArray_real_T *y);
static void gpuEmxMemcpyCpuToGpu_real_T(const emxArray_real_T *cpu,
  emxArray_real_T *inter, emxArray_real_T *gpu);
static void gpuEmxMemcpyGpuToCpu_real_T(emxArray_real_T *cpu, emxArray_real_T
  *inter);

// Function Definitions
//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const emxArray_real_T *x
//                real_T scale
//                emxArray_real_T *y
// Return Type  : void
//
static __global__ __launch_bounds__(512, 1) void resident_kernel1(const
  emxArray_real_T *x, real_T scale, emxArray_real_T *y)
{
  uint64_T gStride;
  uint64_T gThreadId;
  int32_T n;
  gThreadId = mwGetGlobalThreadIndex();
  gStride = mwGetTotalThreadsLaunched();
  n = x->size[0] * x->size[1];
  for (uint64_T loopIdx = gThreadId; loopIdx < static_cast<uint64_T>(n); loopIdx +=
       gStride) {
    int32_T k;
    k = static_cast<int32_T>(loopIdx);
    y->data[k] = x->data[k] * scale + static_cast<real_T>(x->size[0]);
  }
}

//
// Arguments    : const emxArray_real_T *cpu
//                emxArray_real_T *inter
//                emxArray_real_T *gpu
// Return Type  : void
//
static void gpuEmxMemcpyCpuToGpu_real_T(const emxArray_real_T *cpu,
  emxArray_real_T *inter, emxArray_real_T *gpu)
{
  int32_T actualSize;
  int32_T i;
  if (inter->numDimensions < cpu->numDimensions) {
    inter->numDimensions = cpu->numDimensions;
    cudaFree(inter->size);
    cudaMalloc(&inter->size, inter->numDimensions * sizeof(int32_T));
  } else {
    inter->numDimensions = cpu->numDimensions;
  }

  actualSize = 1;
  for (i = 0; i < cpu->numDimensions; i++) {
    actualSize *= cpu->size[i];
  }

  if (inter->allocatedSize < actualSize) {
    if (inter->canFreeData) {
      cudaFree(inter->data);
    }

    inter->allocatedSize = actualSize;
    inter->canFreeData = true;
    cudaMalloc(&inter->data, inter->allocatedSize * sizeof(real_T));
  }

  cudaMemcpy(inter->data, cpu->data, actualSize * sizeof(real_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(inter->size, cpu->size, cpu->numDimensions * sizeof(int32_T),
             cudaMemcpyHostToDevice);
  cudaMemcpy(gpu, inter, 32ULL, cudaMemcpyHostToDevice);
}

//
// Arguments    : emxArray_real_T *cpu
//                emxArray_real_T *inter
// Return Type  : void
//
static void gpuEmxMemcpyGpuToCpu_real_T(emxArray_real_T *cpu, emxArray_real_T
  *inter)
{
  int32_T actualSize;
  int32_T i;
  actualSize = 1;
  for (i = 0; i < cpu->numDimensions; i++) {
    actualSize *= cpu->size[i];
  }

  cudaMemcpy(cpu->data, inter->data, actualSize * sizeof(real_T),
             cudaMemcpyDeviceToHost);
}

//
// Arguments    : const emxArray_real_T *x
//                real_T scale
//                emxArray_real_T *y
// Return Type  : void
//
void resident(const emxArray_real_T *x, real_T scale, emxArray_real_T *y)
{
  dim3 grid;
  dim3 block;
  boolean_T validLaunchParams;
  emxArray_real_T inter_x;
  emxArray_real_T inter_y;
  emxArray_real_T *gpu_x;
  emxArray_real_T *gpu_y;
  inter_x.data = NULL;
  inter_x.size = NULL;
  inter_x.allocatedSize = 0;
  inter_x.numDimensions = 0;
  inter_x.canFreeData = false;
  inter_y = inter_x;
  cudaMalloc(&gpu_y, 32ULL);
  cudaMalloc(&gpu_x, 32ULL);
  gpuEmxMemcpyCpuToGpu_real_T(x, &inter_x, gpu_x);
  gpuEmxMemcpyCpuToGpu_real_T(y, &inter_y, gpu_y);
  validLaunchParams = mwGetLaunchParameters(static_cast<real_T>(x->size[0] *
    x->size[1]), &grid, &block, 1024U, 65535U);
  if (validLaunchParams) {
    resident_kernel1<<<grid, block>>>(gpu_x, scale, gpu_y);
  }

  gpuEmxMemcpyGpuToCpu_real_T(y, &inter_y);
  cudaFree(inter_x.data);
  cudaFree(inter_x.size);
  cudaFree(inter_y.data);
  cudaFree(inter_y.size);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
}
