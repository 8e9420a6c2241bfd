// cuFFT for translated host code, over clFFT (library gc2cl::fft): plans made by cufftPlan1d/2d/3d
// and cufftPlanMany (batched, strided and inembed/onembed layouts as cuFFT defines them), the six
// transforms, unnormalised inverse like cuFFT. Executions are enqueued on the runtime's queue in
// stream order. Baked clFFT plans are cached per shape and placement: cufftDestroy frees the
// handle, a later plan of the same shape reuses the baked one. Device pointers are cudaMalloc
// addresses; one at an offset clFFT cannot take as a sub-buffer is staged through a copy.
#ifndef GC2CL_CUFFT_H
#define GC2CL_CUFFT_H

#include "cufft_types.h"
#include "gc2cl_library_detail.h"
#include "opencl_helper.h"

cufftResult cufftPlan1d(cufftHandle* plan, int nx, cufftType type, int batch);
cufftResult cufftPlan2d(cufftHandle* plan, int nx, int ny, cufftType type);
cufftResult cufftPlan3d(cufftHandle* plan, int nx, int ny, int nz, cufftType type);
cufftResult cufftPlanMany(cufftHandle* plan, int rank, int* n, int* inembed, int istride, int idist, int* onembed,
                          int ostride, int odist, cufftType type, int batch);
cufftResult cufftDestroy(cufftHandle plan);
cufftResult cufftExecC2C(cufftHandle plan, cufftComplex* idata, cufftComplex* odata, int direction);
cufftResult cufftExecZ2Z(cufftHandle plan, cufftDoubleComplex* idata, cufftDoubleComplex* odata, int direction);
cufftResult cufftExecR2C(cufftHandle plan, cufftReal* idata, cufftComplex* odata);
cufftResult cufftExecD2Z(cufftHandle plan, cufftDoubleReal* idata, cufftDoubleComplex* odata);
cufftResult cufftExecC2R(cufftHandle plan, cufftComplex* idata, cufftReal* odata);
cufftResult cufftExecZ2D(cufftHandle plan, cufftDoubleComplex* idata, cufftDoubleReal* odata);
// The form a generated cufftCheck() may call before raiseCudaError().
void cufftGetErrorName(cufftResult result, const char** name);
void cufftGetErrorString(cufftResult result, const char** text);

#endif  // GC2CL_CUFFT_H
