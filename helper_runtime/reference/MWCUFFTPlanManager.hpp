// MWCUFFTPlanManager.hpp for the CPU reference: GPU Coder's cached cuFFT plans over the reference's
// cufft.h, with helper_runtime/include's contract: the same arguments give the same handle for the
// whole process, and the output layout is the input's (onembed = inembed, ostride = istride,
// odist = idist).
#ifndef GC2CL_REFERENCE_MW_CUFFT_PLAN_MANAGER_HPP
#define GC2CL_REFERENCE_MW_CUFFT_PLAN_MANAGER_HPP
#define GC2CL_MW_CUFFT_PLAN_MANAGER_HPP  // helper_runtime/include's version must not follow

#include <map>
#include <tuple>
#include <vector>

#include "cufft.h"

inline cufftHandle acquireCUFFTPlan(int rank, int* n, int* inembed, int istride, int idist, cufftType type,
                                    int batch) {
  using Key = std::tuple<std::vector<int>, std::vector<int>, int, int, int, int>;
  static std::map<Key, cufftHandle> acquired;
  const int count = rank > 0 && rank <= 3 && n != nullptr ? rank : 0;
  std::vector<int> nv(n, n + count), ev;
  if (inembed != nullptr) ev.assign(inembed, inembed + count);
  const Key key{nv, ev, istride, idist, static_cast<int>(type), batch};
  auto found = acquired.find(key);
  if (found != acquired.end()) return found->second;
  cufftHandle plan = 0;  // executing handle 0 answers CUFFT_INVALID_PLAN
  if (cufftPlanMany(&plan, rank, n, inembed, istride, idist, inembed, istride, idist, type, batch) != CUFFT_SUCCESS)
    return 0;
  acquired.emplace(key, plan);
  return plan;
}
// The older GPU Coder form: `batch` transforms of length nelem, idist apart, unit stride.
inline cufftHandle acquireCUFFTPlan(int nelem, cufftType type, int batch, int idist) {
  int n = nelem;
  return acquireCUFFTPlan(1, &n, &n, 1, idist, type, batch);
}

namespace mw {
inline void cufftExecC2CInPlace(cufftHandle plan, cufftComplex* data, int direction) {
  ::cufftExecC2C(plan, data, data, direction);
}
inline void cufftExecZ2ZInPlace(cufftHandle plan, cufftDoubleComplex* data, int direction) {
  ::cufftExecZ2Z(plan, data, data, direction);
}
}  // namespace mw

#endif  // GC2CL_REFERENCE_MW_CUFFT_PLAN_MANAGER_HPP
