//
// File: flags.cu
//
// GPU Coder version                    : 23.2
//

// Include Files
#include "opencl_helper.h"
#include "MWCudaDimUtility.hpp"
#include "MWCudaMemoryFunctions.hpp"
#include "MWErrorCodeUtils.hpp"
#include "rtwtypes.h"
#include <cstdio>
#include <cstdlib>

// Function Declarations
static void checkCudaError(cudaError_t errCode, const char *file, uint32_T line);

static const gc2cl::ProgramRef gc2cl_program{"flags.cl", nullptr};

static void raiseCudaError(int32_T errCode, const char *file, uint32_T line,
  const char *errorName, const char *errorString);

// Function Definitions
//
// Arguments    : cudaError_t errCode
//                const char *file
//                uint32_T line
// Return Type  : void
//
static void checkCudaError(cudaError_t errCode, const char *file, uint32_T line)
{
  if (errCode != cudaSuccess) {
    raiseCudaError(errCode, file, line, cudaGetErrorName(errCode),
                   cudaGetErrorString(errCode));
  }
}

/* gc2cl: kernel flags_kernel1 moved to flags.cl */

//
// Arguments    : int32_T errCode
//                const char *file
//                uint32_T line
//                const char *errorName
//                const char *errorString
// Return Type  : void
//
static void raiseCudaError(int32_T errCode, const char *file, uint32_T line,
  const char *errorName, const char *errorString)
{
  printf("ERR[%d] %s:%s in file %s at line %d\nExiting program execution ...\n",
         errCode, errorName, errorString, file, line);
  exit(errCode);
}

//
// Arguments    : real32_T x[256]
// Return Type  : void
//
void flags(real32_T x[256])
{
  real32_T (*gpu_x)[256];
  boolean_T x_outdatedOnCpu;
  boolean_T x_outdatedOnGpu;
#define CUDACHECK(call) checkCudaError(call, __FILE__, __LINE__)
  CUDACHECK(mwCudaMalloc(&gpu_x, 1024ULL));
  x_outdatedOnCpu = false;
  x_outdatedOnGpu = true;
  for (int32_T k{0}; k < 2; k++) {
    if (x_outdatedOnGpu) {
      CUDACHECK(cudaMemcpy(*gpu_x, &x[0], 1024ULL, cudaMemcpyHostToDevice));
    }

    x_outdatedOnGpu = false;
    gc2cl::launch(gc2cl_program, "flags_kernel1", dim3(1U, 1U, 1U), dim3(256U, 1U, 1U),
        {gc2cl::global_arg(*gpu_x)});
    CUDACHECK(cudaGetLastError());
    x_outdatedOnCpu = true;
    if (x_outdatedOnCpu) {
      CUDACHECK(cudaMemcpy(&x[0], *gpu_x, 1024ULL, cudaMemcpyDeviceToHost));
    }

    x_outdatedOnCpu = false;
    x[0] += 1.0F;
    x_outdatedOnGpu = true;
  }

  CUDACHECK(mwCudaFree(*gpu_x));
#undef CUDACHECK
}
