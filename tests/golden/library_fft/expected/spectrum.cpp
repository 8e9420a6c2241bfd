//
// File: spectrum.cu
//
// GPU Coder version                    : 2.0
//

// Include Files
#include "opencl_helper.h"
#include "spectrum.h"
#include "rtwtypes.h"
#include "MWCUFFTPlanManager.hpp"
#include "cufft.h"

// Variable Definitions
static cufftHandle *cufftGlobalHandlePtr = NULL;
static int32_T cufftGlobalSize = 0;
static int32_T cufftGlobalBatch = 0;
static cufftType_t cufftGlobalType = CUFFT_R2C;
static int32_T cufftGlobalDist = 0;

// Function Declarations
static void cufftEnsureDestruction();
static void cufftEnsureInitialization(int32_T nelem, cufftType_t type, int32_T
  batch, int32_T idist);

// Function Definitions
//
// Arguments    : void
// Return Type  : void
//
static void cufftEnsureDestruction()
{
  if (cufftGlobalHandlePtr != NULL) {
    cufftDestroy(*cufftGlobalHandlePtr);
    delete cufftGlobalHandlePtr;
    cufftGlobalHandlePtr = NULL;
  }
}

//
// Arguments    : int32_T nelem
//                cufftType_t type
//                int32_T batch
//                int32_T idist
// Return Type  : void
//
static void cufftEnsureInitialization(int32_T nelem, cufftType_t type, int32_T
  batch, int32_T idist)
{
  if ((cufftGlobalHandlePtr == NULL) || (nelem != cufftGlobalSize) || (type !=
       cufftGlobalType) || (batch != cufftGlobalBatch) || (idist !=
       cufftGlobalDist)) {
    cufftEnsureDestruction();
    cufftGlobalHandlePtr = new cufftHandle;
    cufftPlanMany(cufftGlobalHandlePtr, 1, &nelem, &nelem, 1, idist, &nelem, 1,
                  idist, type, batch);
    cufftGlobalSize = nelem;
    cufftGlobalType = type;
    cufftGlobalBatch = batch;
    cufftGlobalDist = idist;
  }
}

//
// Arguments    : const creal_T x[64]
//                creal_T y[64]
//                creal_T z[32]
// Return Type  : void
//
void spectrum(const creal_T x[64], creal_T y[64], creal_T z[32])
{
  creal_T (*gpu_x)[64];
  creal_T (*gpu_y)[64];
  creal_T (*gpu_z)[32];
  cufftHandle fftPlanHandle;
  int32_T n;
  cudaMalloc(&gpu_z, 512ULL);
  cudaMalloc(&gpu_y, 1024ULL);
  cudaMalloc(&gpu_x, 1024ULL);
  cudaMemcpy(*gpu_x, &x[0], 1024ULL, cudaMemcpyHostToDevice);
  cufftEnsureInitialization(16, CUFFT_Z2Z, 4, 16);
  cufftExecZ2Z(*cufftGlobalHandlePtr, (cufftDoubleComplex *)&(*gpu_x)[0],
               (cufftDoubleComplex *)&(*gpu_y)[0], CUFFT_FORWARD);
  cudaMemcpy(&y[0], *gpu_y, 1024ULL, cudaMemcpyDeviceToHost);
  cudaMemcpy(*gpu_z, &x[0], 512ULL, cudaMemcpyHostToDevice);
  n = 32;
  fftPlanHandle = acquireCUFFTPlan(1, &n, &n, 1, 1, CUFFT_Z2Z, 1);
  cufftExecZ2Z(fftPlanHandle, (cufftDoubleComplex *)&(*gpu_z)[0],
               (cufftDoubleComplex *)&(*gpu_z)[0], CUFFT_INVERSE);
  cudaMemcpy(&z[0], *gpu_z, 512ULL, cudaMemcpyDeviceToHost);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
  cudaFree(*gpu_z);
}

//
// File trailer for spectrum.cu
//
// [EOF]
//
