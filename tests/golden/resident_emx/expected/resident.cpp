//
// File: resident.cu
//
// GPU Coder version                    : 1.4
//

// Include Files
#include "opencl_helper.h"
#include "resident.h"
#include "MWCudaDimUtility.h"
#include "MWLaunchParametersUtilities.h"

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"resident.cl", nullptr};

static void gpuEmxMemcpyCpuToGpu_real_T(const emxArray_real_T *cpu,
  emxArray_real_T *inter, emxArray_real_T *gpu);
static void gpuEmxMemcpyGpuToCpu_real_T(emxArray_real_T *cpu, emxArray_real_T
  *inter);

/* gc2cl: kernel resident_kernel1 moved to resident.cl */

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
    gc2cl::launch(gc2cl_program, "resident_kernel1", grid, block,
        {gc2cl::global_arg(gc2cl::resident_emx_data(gpu_x)),
        gc2cl::global_arg(gc2cl::resident_emx_size(gpu_x)), gc2cl::scalar_arg<real_T>(scale),
        gc2cl::global_arg(gc2cl::resident_emx_data(gpu_y)),
        gc2cl::global_arg(gc2cl::resident_emx_size(gpu_y))});
  }

  gpuEmxMemcpyGpuToCpu_real_T(y, &inter_y);
  cudaFree(inter_x.data);
  cudaFree(inter_x.size);
  cudaFree(inter_y.data);
  cudaFree(inter_y.size);
  cudaFree(gpu_x);
  cudaFree(gpu_y);
}
