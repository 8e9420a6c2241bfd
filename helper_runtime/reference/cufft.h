// cufft.h for the CPU reference: the cuFFT subset helper_runtime/include/cufft.h translates
// (cufftPlan1d/2d/3d, cufftPlanMany with cuFFT's basic and advanced layouts, the six transforms),
// over FFTW3 on host memory. Unnormalised in both directions, as cuFFT. Each execution plans with
// FFTW_ESTIMATE on the very arrays it is given (which never touches their contents), so a plan
// needs no alignment assumption. The reference links -lfftw3 -lfftw3f when an export calls cufft.
#ifndef GC2CL_REFERENCE_CUFFT_H
#define GC2CL_REFERENCE_CUFFT_H
#define GC2CL_CUFFT_H  // helper_runtime/include's translated cufft.h must not follow

#include <fftw3.h>

#include <cstring>
#include <map>
#include <vector>

#include "cuda_reference.h"
#include "cufft_types.h"

namespace gc2cl_ref {
namespace fft {

// A plan is its arguments; the layout is resolved at execution, where in-place is known.
struct Plan {
  std::vector<int> n, inembed, onembed;  // cuFFT order: n[0] slowest; embeds empty = basic layout
  int istride = 1, idist = 0, ostride = 1, odist = 0, batch = 1;
  cufftType type = CUFFT_C2C;
};

inline std::map<cufftHandle, Plan>& plans() {
  static std::map<cufftHandle, Plan> table;
  return table;
}

// One side of a transform as FFTW's advanced interface takes it.
struct Side {
  std::vector<int> embed;
  int stride = 1, dist = 0;
  std::size_t extent = 0;  // elements spanned by all batches
};

enum class Real { none, input, output };

// cuFFT's layouts: advanced as given; basic packed, except that an in-place real transform pads the
// real rows to 2 * (n / 2 + 1) elements. The complex side of a real transform holds n / 2 + 1
// elements along the fastest dimension.
inline void sides(const Plan& p, Real real, bool in_place, Side* in, Side* out) {
  const std::size_t rank = p.n.size();
  const int last = p.n.back(), half = last / 2 + 1;
  auto make = [&](const std::vector<int>& embed, int stride, int dist, bool is_real, bool basic, Side* s) {
    std::vector<int> logical = p.n;  // the side's element counts per dimension
    if (!is_real && real != Real::none) logical.back() = half;
    if (basic) {
      s->embed = logical;
      if (is_real && in_place) s->embed.back() = 2 * half;
      s->stride = 1;
      s->dist = 1;
      for (int e : s->embed) s->dist *= e;
    } else {
      s->embed = embed;
      s->stride = stride;
      s->dist = dist;
    }
    // The last element's offset inside one batch, then the batches.
    std::size_t last_offset = 0, step = static_cast<std::size_t>(s->stride);
    for (std::size_t d = rank; d-- > 0;) {
      last_offset += static_cast<std::size_t>(logical[d] - 1) * step;
      step *= static_cast<std::size_t>(s->embed[d]);
    }
    s->extent = static_cast<std::size_t>(p.batch - 1) * static_cast<std::size_t>(s->dist) + last_offset + 1;
  };
  const bool basic = p.inembed.empty() || p.onembed.empty();  // cuFFT ignores both when either is null
  make(p.inembed, p.istride, p.idist, real == Real::input, basic, in);
  make(p.onembed, p.ostride, p.odist, real == Real::output, basic, out);
}

inline cufftResult make_plan(cufftHandle* handle, int rank, const int* n, const int* inembed, int istride,
                             int idist, const int* onembed, int ostride, int odist, cufftType type, int batch) {
  if (handle == nullptr) return CUFFT_INVALID_VALUE;
  switch (type) {
    case CUFFT_R2C: case CUFFT_C2R: case CUFFT_C2C: case CUFFT_D2Z: case CUFFT_Z2D: case CUFFT_Z2Z: break;
    default: return CUFFT_INVALID_TYPE;
  }
  if (rank < 1 || rank > 3 || n == nullptr || batch < 1) return CUFFT_INVALID_SIZE;
  Plan p;
  p.n.assign(n, n + rank);
  for (int v : p.n) {
    if (v < 1) return CUFFT_INVALID_SIZE;
  }
  if (inembed != nullptr && onembed != nullptr) {
    p.inembed.assign(inembed, inembed + rank);
    p.onembed.assign(onembed, onembed + rank);
    if (istride < 1 || ostride < 1 || idist < 1 || odist < 1) return CUFFT_INVALID_VALUE;
    for (int d = 1; d < rank; ++d) {  // cuFFT reads embed[0] never, the others must hold n
      if (p.inembed[d] < 1 || p.onembed[d] < 1) return CUFFT_INVALID_SIZE;
    }
  }
  p.istride = istride;
  p.idist = idist;
  p.ostride = ostride;
  p.odist = odist;
  p.batch = batch;
  p.type = type;
  static cufftHandle next = 1;
  *handle = next++;
  plans()[*handle] = p;
  return CUFFT_SUCCESS;
}

// FFTW's two precisions under one set of names.
template <class R> struct Fftw;
template <> struct Fftw<double> {
  using complex = fftw_complex;
  using plan = fftw_plan;
  static plan dft(int rank, const int* n, int howmany, complex* in, const int* ie, int is, int id, complex* out,
                  const int* oe, int os, int od, int sign) {
    return fftw_plan_many_dft(rank, n, howmany, in, ie, is, id, out, oe, os, od, sign, FFTW_ESTIMATE);
  }
  static plan r2c(int rank, const int* n, int howmany, double* in, const int* ie, int is, int id, complex* out,
                  const int* oe, int os, int od) {
    return fftw_plan_many_dft_r2c(rank, n, howmany, in, ie, is, id, out, oe, os, od, FFTW_ESTIMATE);
  }
  static plan c2r(int rank, const int* n, int howmany, complex* in, const int* ie, int is, int id, double* out,
                  const int* oe, int os, int od) {
    return fftw_plan_many_dft_c2r(rank, n, howmany, in, ie, is, id, out, oe, os, od, FFTW_ESTIMATE);
  }
  static void run(plan p) { fftw_execute(p); }
  static void destroy(plan p) { fftw_destroy_plan(p); }
};
template <> struct Fftw<float> {
  using complex = fftwf_complex;
  using plan = fftwf_plan;
  static plan dft(int rank, const int* n, int howmany, complex* in, const int* ie, int is, int id, complex* out,
                  const int* oe, int os, int od, int sign) {
    return fftwf_plan_many_dft(rank, n, howmany, in, ie, is, id, out, oe, os, od, sign, FFTW_ESTIMATE);
  }
  static plan r2c(int rank, const int* n, int howmany, float* in, const int* ie, int is, int id, complex* out,
                  const int* oe, int os, int od) {
    return fftwf_plan_many_dft_r2c(rank, n, howmany, in, ie, is, id, out, oe, os, od, FFTW_ESTIMATE);
  }
  static plan c2r(int rank, const int* n, int howmany, complex* in, const int* ie, int is, int id, float* out,
                  const int* oe, int os, int od) {
    return fftwf_plan_many_dft_c2r(rank, n, howmany, in, ie, is, id, out, oe, os, od, FFTW_ESTIMATE);
  }
  static void run(plan p) { fftwf_execute(p); }
  static void destroy(plan p) { fftwf_destroy_plan(p); }
};

// R: the real type; In/Out: the element types of the two sides (R or a cuComplex type).
template <class R, class In, class Out>
cufftResult execute(cufftHandle handle, cufftType expected, In* idata, Out* odata, int direction) {
  auto found = plans().find(handle);
  if (found == plans().end()) return CUFFT_INVALID_PLAN;
  const Plan& p = found->second;
  if (p.type != expected) return CUFFT_INVALID_TYPE;
  if (idata == nullptr || odata == nullptr) return CUFFT_INVALID_VALUE;
  constexpr bool in_real = sizeof(In) == sizeof(R), out_real = sizeof(Out) == sizeof(R);
  const Real real = in_real ? Real::input : out_real ? Real::output : Real::none;
  if (real == Real::none && direction != CUFFT_FORWARD && direction != CUFFT_INVERSE) return CUFFT_INVALID_VALUE;
  const bool in_place = static_cast<const void*>(idata) == static_cast<const void*>(odata);
  Side in, out;
  sides(p, real, in_place, &in, &out);
  // Both sides lie in device memory, as on CUDA (where anything else is an illegal address).
  if (!device_range_ok(idata, in.extent * sizeof(In)) || !device_range_ok(odata, out.extent * sizeof(Out)))
    return CUFFT_EXEC_FAILED;
  using F = Fftw<R>;
  using C = typename F::complex;
  const int rank = static_cast<int>(p.n.size());
  typename F::plan plan = nullptr;
  std::vector<In> copy;
  if constexpr (in_real) {
    plan = F::r2c(rank, p.n.data(), p.batch, reinterpret_cast<R*>(idata), in.embed.data(), in.stride, in.dist,
                  reinterpret_cast<C*>(odata), out.embed.data(), out.stride, out.dist);
  } else if constexpr (out_real) {
    // FFTW's c2r overwrites its input and cannot be told not to for rank > 1; cuFFT keeps an
    // out-of-place input, so FFTW gets a copy (in place, the input is the output anyway).
    In* source = idata;
    if (!in_place) {
      copy.assign(idata, idata + in.extent);
      source = copy.data();
    }
    plan = F::c2r(rank, p.n.data(), p.batch, reinterpret_cast<C*>(source), in.embed.data(), in.stride, in.dist,
                  reinterpret_cast<R*>(odata), out.embed.data(), out.stride, out.dist);
  } else {
    plan = F::dft(rank, p.n.data(), p.batch, reinterpret_cast<C*>(idata), in.embed.data(), in.stride, in.dist,
                  reinterpret_cast<C*>(odata), out.embed.data(), out.stride, out.dist,
                  direction == CUFFT_FORWARD ? FFTW_FORWARD : FFTW_BACKWARD);
  }
  if (plan == nullptr) return CUFFT_EXEC_FAILED;  // a layout FFTW refuses
  F::run(plan);
  F::destroy(plan);
  return CUFFT_SUCCESS;
}

}  // namespace fft
}  // namespace gc2cl_ref

inline cufftResult cufftPlanMany(cufftHandle* plan, int rank, int* n, int* inembed, int istride, int idist,
                                 int* onembed, int ostride, int odist, cufftType type, int batch) {
  return gc2cl_ref::fft::make_plan(plan, rank, n, inembed, istride, idist, onembed, ostride, odist, type, batch);
}
inline cufftResult cufftPlan1d(cufftHandle* plan, int nx, cufftType type, int batch) {
  return gc2cl_ref::fft::make_plan(plan, 1, &nx, nullptr, 1, 0, nullptr, 1, 0, type, batch);
}
inline cufftResult cufftPlan2d(cufftHandle* plan, int nx, int ny, cufftType type) {
  const int n[2] = {nx, ny};
  return gc2cl_ref::fft::make_plan(plan, 2, n, nullptr, 1, 0, nullptr, 1, 0, type, 1);
}
inline cufftResult cufftPlan3d(cufftHandle* plan, int nx, int ny, int nz, cufftType type) {
  const int n[3] = {nx, ny, nz};
  return gc2cl_ref::fft::make_plan(plan, 3, n, nullptr, 1, 0, nullptr, 1, 0, type, 1);
}
inline cufftResult cufftDestroy(cufftHandle plan) {
  return gc2cl_ref::fft::plans().erase(plan) == 1 ? CUFFT_SUCCESS : CUFFT_INVALID_PLAN;
}
inline cufftResult cufftExecC2C(cufftHandle plan, cufftComplex* idata, cufftComplex* odata, int direction) {
  return gc2cl_ref::fft::execute<float>(plan, CUFFT_C2C, idata, odata, direction);
}
inline cufftResult cufftExecZ2Z(cufftHandle plan, cufftDoubleComplex* idata, cufftDoubleComplex* odata,
                                int direction) {
  return gc2cl_ref::fft::execute<double>(plan, CUFFT_Z2Z, idata, odata, direction);
}
inline cufftResult cufftExecR2C(cufftHandle plan, cufftReal* idata, cufftComplex* odata) {
  return gc2cl_ref::fft::execute<float>(plan, CUFFT_R2C, idata, odata, CUFFT_FORWARD);
}
inline cufftResult cufftExecD2Z(cufftHandle plan, cufftDoubleReal* idata, cufftDoubleComplex* odata) {
  return gc2cl_ref::fft::execute<double>(plan, CUFFT_D2Z, idata, odata, CUFFT_FORWARD);
}
inline cufftResult cufftExecC2R(cufftHandle plan, cufftComplex* idata, cufftReal* odata) {
  return gc2cl_ref::fft::execute<float>(plan, CUFFT_C2R, idata, odata, CUFFT_INVERSE);
}
inline cufftResult cufftExecZ2D(cufftHandle plan, cufftDoubleComplex* idata, cufftDoubleReal* odata) {
  return gc2cl_ref::fft::execute<double>(plan, CUFFT_Z2D, idata, odata, CUFFT_INVERSE);
}

inline void cufftGetErrorName(cufftResult result, const char** name) {
  if (name == nullptr) return;
  switch (result) {
    case CUFFT_SUCCESS: *name = "CUFFT_SUCCESS"; return;
    case CUFFT_INVALID_PLAN: *name = "CUFFT_INVALID_PLAN"; return;
    case CUFFT_ALLOC_FAILED: *name = "CUFFT_ALLOC_FAILED"; return;
    case CUFFT_INVALID_TYPE: *name = "CUFFT_INVALID_TYPE"; return;
    case CUFFT_INVALID_VALUE: *name = "CUFFT_INVALID_VALUE"; return;
    case CUFFT_INTERNAL_ERROR: *name = "CUFFT_INTERNAL_ERROR"; return;
    case CUFFT_EXEC_FAILED: *name = "CUFFT_EXEC_FAILED"; return;
    case CUFFT_SETUP_FAILED: *name = "CUFFT_SETUP_FAILED"; return;
    case CUFFT_INVALID_SIZE: *name = "CUFFT_INVALID_SIZE"; return;
    case CUFFT_UNALIGNED_DATA: *name = "CUFFT_UNALIGNED_DATA"; return;
    case CUFFT_NOT_SUPPORTED: *name = "CUFFT_NOT_SUPPORTED"; return;
  }
  *name = "CUFFT_UNKNOWN";
}
inline void cufftGetErrorString(cufftResult result, const char** text) { cufftGetErrorName(result, text); }

#endif  // GC2CL_REFERENCE_CUFFT_H
