// cuFFT over clFFT: plan handles (a cuFFT layout each), baked clFFT plans cached per (layout,
// placement) for the runtime's context, and the six executions on the runtime's queue. Operands
// at an offset are passed as sub-buffers where the device's base-address alignment allows, and
// otherwise staged through a scratch buffer (copied in and out on the same queue, in order).
#include <clFFT.h>

#include <algorithm>
#include <cstdlib>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

#include "MWCUFFTPlanManager.hpp"
#include "fft_layout.h"
#include "library_bridge.h"
#include "runtime.h"

namespace gc2cl {
namespace fft {
namespace {

enum class Placement { in_place, out_of_place };

struct Registry {
  std::map<cufftHandle, FftLayout> handles;
  cufftHandle next = 1;
  // Keyed by the layout (by value) and the placement.
  std::map<std::tuple<cufftType, std::vector<size_t>, size_t, std::vector<size_t>, size_t, std::vector<size_t>, size_t,
                      Placement>,
           clfftPlanHandle>
      baked;
  ContextWatch context;
  bool setup = false;
  // acquireCUFFTPlan's cache: its arguments -> handle.
  std::map<std::tuple<int, std::vector<int>, std::vector<int>, int, int, int, int>, cufftHandle> acquired;
};

Registry& registry() {
  static auto* r = new Registry();  // never destroyed: clFFT may be gone at static destruction
  return *r;
}

cufftResult failure(cufftResult r, const std::string& why) {
  set_library_error(why);
  return r;
}

clfftLayout side_layout(const FftLayout& l, bool output) {
  const bool real = output ? l.kind == Kind::c2r : l.kind == Kind::r2c;
  if (real) return CLFFT_REAL;
  if (l.kind == Kind::c2c) return CLFFT_COMPLEX_INTERLEAVED;
  return CLFFT_HERMITIAN_INTERLEAVED;
}

// The baked plan for `l` at `placement`, made on first use.
cufftResult baked_plan(LibraryCall& call, const FftLayout& l, Placement placement, clfftPlanHandle* out) {
  Registry& r = registry();
  if (!r.setup) {
    clfftSetupData data;
    if (clfftInitSetupData(&data) != CLFFT_SUCCESS || clfftSetup(&data) != CLFFT_SUCCESS)
      return failure(CUFFT_SETUP_FAILED, "clfftSetup failed");
    r.setup = true;
    // Registered after the OpenCL implementation is loaded, so it runs before that tears down;
    // clFFT otherwise warns at exit that its resources were not freed. Not under AddressSanitizer:
    // clFFT 2.12's teardown deletes its actions through a base pointer of another size, which ASan
    // reports as new-delete-type-mismatch (a clFFT bug; the process is exiting anyway).
#if !defined(__SANITIZE_ADDRESS__)
    std::atexit([] { clfftTeardown(); });
#endif
  }
  // Plans belong to a context: after a runtime restart the old ones are of no use. (Contexts the
  // watch has seen stay alive, so destroying the old plans is safe.)
  if (r.context.changed(call.context())) {
    for (auto& entry : r.baked) clfftDestroyPlan(&entry.second);
    r.baked.clear();
  }
  const auto key = std::make_tuple(l.type, l.lengths, l.batch, l.in.strides, l.in.distance, l.out.strides,
                                   l.out.distance, placement);
  auto found = r.baked.find(key);
  if (found != r.baked.end()) {
    *out = found->second;
    return CUFFT_SUCCESS;
  }
  const clfftDim dim = l.lengths.size() == 1 ? CLFFT_1D : l.lengths.size() == 2 ? CLFFT_2D : CLFFT_3D;
  std::vector<size_t> lengths = l.lengths, in_strides = l.in.strides, out_strides = l.out.strides;
  clfftPlanHandle plan = 0;
  clfftStatus s = clfftCreateDefaultPlan(&plan, call.context(), dim, lengths.data());
  if (s == CLFFT_SUCCESS) s = clfftSetPlanPrecision(plan, l.double_precision ? CLFFT_DOUBLE : CLFFT_SINGLE);
  if (s == CLFFT_SUCCESS) s = clfftSetLayout(plan, side_layout(l, false), side_layout(l, true));
  if (s == CLFFT_SUCCESS)
    s = clfftSetResultLocation(plan, placement == Placement::in_place ? CLFFT_INPLACE : CLFFT_OUTOFPLACE);
  if (s == CLFFT_SUCCESS) s = clfftSetPlanBatchSize(plan, l.batch);
  if (s == CLFFT_SUCCESS) s = clfftSetPlanInStride(plan, dim, in_strides.data());
  if (s == CLFFT_SUCCESS) s = clfftSetPlanOutStride(plan, dim, out_strides.data());
  if (s == CLFFT_SUCCESS) s = clfftSetPlanDistance(plan, l.in.distance, l.out.distance);
  // cuFFT's inverse is unnormalised; clFFT scales its backward transform by 1/N by default.
  if (s == CLFFT_SUCCESS) s = clfftSetPlanScale(plan, CLFFT_BACKWARD, 1.0f);
  if (s == CLFFT_SUCCESS) s = clfftBakePlan(plan, 1, call.queue(), nullptr, nullptr);
  if (s != CLFFT_SUCCESS) {
    if (plan) clfftDestroyPlan(&plan);
    return failure(CUFFT_SETUP_FAILED, "clFFT could not make the plan (status " + std::to_string(s) + ")");
  }
  r.baked.emplace(key, plan);
  *out = plan;
  return CUFFT_SUCCESS;
}

// A device operand as a cl_mem clFFT can take (no offset), staged when it must be.
class Operand {
 public:
  Operand(LibraryCall& call, const void* p, size_t bytes, const char* what) : m_call(call), m_bytes(bytes) {
    if (!call.resolve(p, bytes, what, &m_range)) return;
    if (m_range.offset == 0) {
      m_mem = m_range.buffer;
    } else {
      Runtime& rt = Runtime::instance();
      const Allocation* a = rt.memory().table().find(reinterpret_cast<uintptr_t>(p));
      if (a && m_range.offset % rt.stream().base_address_align() == 0 &&
          rt.stream().sub_buffer(m_range.buffer, a->size, m_range.offset, &m_mem) == cudaSuccess) {
        // the stream owns and caches the sub-buffer
      } else {
        cl_int err = CL_SUCCESS;
        m_scratch = clCreateBuffer(call.context(), CL_MEM_READ_WRITE, bytes, nullptr, &err);
        if (err != CL_SUCCESS ||
            clEnqueueCopyBuffer(*call.queue(), m_range.buffer, m_scratch, m_range.offset, 0, bytes, 0, nullptr,
                                nullptr) != CL_SUCCESS) {
          set_library_error(std::string(what) + ": staging the operand at its offset failed");
          return;
        }
        m_mem = m_scratch;
      }
    }
    m_ok = true;
  }
  ~Operand() {
    if (m_scratch) clReleaseMemObject(m_scratch);  // OpenCL keeps it until queued copies finish
  }
  bool ok() const { return m_ok; }
  cl_mem mem() const { return m_mem; }
  // Copies a staged output back into place (in queue order).
  bool write_back() {
    if (!m_scratch) return true;
    return clEnqueueCopyBuffer(*m_call.queue(), m_scratch, m_range.buffer, 0, m_range.offset, m_bytes, 0, nullptr,
                               nullptr) == CL_SUCCESS;
  }

 private:
  LibraryCall& m_call;
  size_t m_bytes;
  DeviceRange m_range;
  cl_mem m_mem = nullptr;
  cl_mem m_scratch = nullptr;
  bool m_ok = false;
};

cufftResult execute(cufftHandle handle, const void* idata, void* odata, clfftDirection direction, cufftType expected) {
  LibraryCall call;
  if (!call.ok()) return CUFFT_SETUP_FAILED;
  Registry& r = registry();
  auto found = r.handles.find(handle);
  if (found == r.handles.end()) return failure(CUFFT_INVALID_PLAN, "unknown cufftHandle " + std::to_string(handle));
  const bool in_place = idata == odata;
  FftLayout l = found->second;
  if (l.type != expected) return failure(CUFFT_INVALID_TYPE, "the plan's cufftType does not match the exec call");
  if (l.basic && l.kind != Kind::c2c && in_place) {
    // cuFFT pads the real rows of an in-place packed real transform: redo the layout so.
    std::vector<int> n(l.lengths.rbegin(), l.lengths.rend());
    std::vector<int> dims(n.begin(), n.end());
    make_layout(static_cast<int>(n.size()), dims.data(), nullptr, 1, 1, nullptr, 1, 1, l.type,
                static_cast<int>(l.batch), true, &l);
  }
  clfftPlanHandle plan = 0;
  const cufftResult b = baked_plan(call, l, in_place ? Placement::in_place : Placement::out_of_place, &plan);
  if (b != CUFFT_SUCCESS) return b;
  const size_t in_bytes = extent(l, l.in, false) * element_bytes(l, false);
  const size_t out_bytes = extent(l, l.out, true) * element_bytes(l, true);
  Operand in(call, idata, in_place ? std::max(in_bytes, out_bytes) : in_bytes, "idata");
  if (!in.ok()) return CUFFT_INVALID_VALUE;
  if (in_place) {
    cl_mem mem = in.mem();
    if (clfftEnqueueTransform(plan, direction, 1, call.queue(), 0, nullptr, nullptr, &mem, nullptr, nullptr) !=
            CLFFT_SUCCESS ||
        !in.write_back())
      return failure(CUFFT_EXEC_FAILED, "clfftEnqueueTransform failed");
    return CUFFT_SUCCESS;
  }
  Operand out(call, odata, out_bytes, "odata");
  if (!out.ok()) return CUFFT_INVALID_VALUE;
  cl_mem in_mem = in.mem(), out_mem = out.mem();
  if (clfftEnqueueTransform(plan, direction, 1, call.queue(), 0, nullptr, nullptr, &in_mem, &out_mem, nullptr) !=
          CLFFT_SUCCESS ||
      !out.write_back())
    return failure(CUFFT_EXEC_FAILED, "clfftEnqueueTransform failed");
  return CUFFT_SUCCESS;
}

clfftDirection c2c_direction(int direction) { return direction == CUFFT_INVERSE ? CLFFT_BACKWARD : CLFFT_FORWARD; }

}  // namespace
}  // namespace fft
}  // namespace gc2cl

using namespace gc2cl::fft;

cufftResult cufftPlanMany(cufftHandle* plan, int rank, int* n, int* inembed, int istride, int idist, int* onembed,
                          int ostride, int odist, cufftType type, int batch) {
  if (!plan) return failure(CUFFT_INVALID_VALUE, "cufftPlanMany: plan is null");
  FftLayout l;
  const std::string bad = make_layout(rank, n, inembed, istride, idist, onembed, ostride, odist, type, batch, false, &l);
  if (!bad.empty()) return failure(type == CUFFT_C2C || type == CUFFT_Z2Z || type == CUFFT_R2C || type == CUFFT_D2Z ||
                                           type == CUFFT_C2R || type == CUFFT_Z2D
                                       ? CUFFT_INVALID_SIZE
                                       : CUFFT_INVALID_TYPE,
                                   "cufftPlanMany: " + bad);
  gc2cl::LibraryCall call;  // the registry is guarded by the runtime's lock
  if (!call.ok()) return CUFFT_SETUP_FAILED;
  Registry& r = registry();
  *plan = r.next++;
  r.handles.emplace(*plan, l);
  return CUFFT_SUCCESS;
}

cufftResult cufftPlan1d(cufftHandle* plan, int nx, cufftType type, int batch) {
  return cufftPlanMany(plan, 1, &nx, nullptr, 1, 0, nullptr, 1, 0, type, batch);
}
cufftResult cufftPlan2d(cufftHandle* plan, int nx, int ny, cufftType type) {
  int n[2] = {nx, ny};
  return cufftPlanMany(plan, 2, n, nullptr, 1, 0, nullptr, 1, 0, type, 1);
}
cufftResult cufftPlan3d(cufftHandle* plan, int nx, int ny, int nz, cufftType type) {
  int n[3] = {nx, ny, nz};
  return cufftPlanMany(plan, 3, n, nullptr, 1, 0, nullptr, 1, 0, type, 1);
}

cufftResult cufftDestroy(cufftHandle plan) {
  gc2cl::LibraryCall call;
  if (registry().handles.erase(plan) == 0) return failure(CUFFT_INVALID_PLAN, "cufftDestroy: unknown handle");
  return CUFFT_SUCCESS;  // the baked plan stays cached for the next plan of this shape
}

cufftResult cufftExecC2C(cufftHandle plan, cufftComplex* idata, cufftComplex* odata, int direction) {
  return execute(plan, idata, odata, c2c_direction(direction), CUFFT_C2C);
}
cufftResult cufftExecZ2Z(cufftHandle plan, cufftDoubleComplex* idata, cufftDoubleComplex* odata, int direction) {
  return execute(plan, idata, odata, c2c_direction(direction), CUFFT_Z2Z);
}
cufftResult cufftExecR2C(cufftHandle plan, cufftReal* idata, cufftComplex* odata) {
  return execute(plan, idata, odata, CLFFT_FORWARD, CUFFT_R2C);
}
cufftResult cufftExecD2Z(cufftHandle plan, cufftDoubleReal* idata, cufftDoubleComplex* odata) {
  return execute(plan, idata, odata, CLFFT_FORWARD, CUFFT_D2Z);
}
cufftResult cufftExecC2R(cufftHandle plan, cufftComplex* idata, cufftReal* odata) {
  return execute(plan, idata, odata, CLFFT_BACKWARD, CUFFT_C2R);
}
cufftResult cufftExecZ2D(cufftHandle plan, cufftDoubleComplex* idata, cufftDoubleReal* odata) {
  return execute(plan, idata, odata, CLFFT_BACKWARD, CUFFT_Z2D);
}

cufftHandle acquireCUFFTPlan(int rank, int* n, int* inembed, int istride, int idist, cufftType type, int batch) {
  std::vector<int> nv(n, n + (rank > 0 ? rank : 0)), ev;
  if (inembed) ev.assign(inembed, inembed + (rank > 0 ? rank : 0));
  const auto key = std::make_tuple(rank, nv, ev, istride, idist, static_cast<int>(type), batch);
  {
    gc2cl::LibraryCall call;
    auto found = registry().acquired.find(key);
    if (found != registry().acquired.end()) return found->second;
  }
  cufftHandle plan = 0;
  if (cufftPlanMany(&plan, rank, n, inembed, istride, idist, inembed, istride, idist, type, batch) != CUFFT_SUCCESS)
    return 0;  // executing handle 0 answers CUFFT_INVALID_PLAN
  gc2cl::LibraryCall call;
  registry().acquired.emplace(key, plan);
  return plan;
}

cufftHandle acquireCUFFTPlan(int nelem, cufftType type, int batch, int idist) {
  int n = nelem;
  return acquireCUFFTPlan(1, &n, &n, 1, idist, type, batch);
}

void cufftGetErrorName(cufftResult result, const char** name) {
  if (!name) return;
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

void cufftGetErrorString(cufftResult result, const char** text) {
  if (!text) return;
  const char* detail = gc2cl::library_error_detail();
  *text = result == CUFFT_SUCCESS ? "success" : (*detail ? detail : "cuFFT error");
}
