// MWCUFFTPlanManager.hpp (gc2cl host emulation): GPU Coder's cached cuFFT plans. acquireCUFFTPlan
// returns the same handle for the same arguments for the whole process; the output layout is the
// input's (onembed = inembed, ostride = istride, odist = idist). Implemented in gc2cl::fft.
#ifndef GC2CL_MW_CUFFT_PLAN_MANAGER_HPP
#define GC2CL_MW_CUFFT_PLAN_MANAGER_HPP

#include "cufft.h"

cufftHandle acquireCUFFTPlan(int rank, int* n, int* inembed, int istride, int idist, cufftType type, int batch);
// The older GPU Coder form: `batch` transforms of length nelem, idist apart, unit stride.
cufftHandle acquireCUFFTPlan(int nelem, cufftType type, int batch, int idist);

namespace mw {
inline void cufftExecC2CInPlace(cufftHandle plan, cufftComplex* data, int direction) {
  ::cufftExecC2C(plan, data, data, direction);
}
inline void cufftExecZ2ZInPlace(cufftHandle plan, cufftDoubleComplex* data, int direction) {
  ::cufftExecZ2Z(plan, data, data, direction);
}
}  // namespace mw

#endif  // GC2CL_MW_CUFFT_PLAN_MANAGER_HPP
