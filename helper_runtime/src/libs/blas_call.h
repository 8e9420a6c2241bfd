// What every cuBLAS entry point shares: the handle, the cuBLAS <-> CLBlast type and enum mapping,
// operands resolved from device pointers to (buffer, element offset) with their extent checked,
// alpha/beta read per pointer mode, and CLBlast status codes mapped to cuBLAS ones.
#ifndef GC2CL_RUNTIME_BLAS_CALL_H
#define GC2CL_RUNTIME_BLAS_CALL_H

#include <clblast.h>

#include <complex>
#include <cstring>
#include <string>

#include "cublas_v2.h"
#include "library_bridge.h"

struct cublasContext {
  cublasPointerMode_t pointer_mode = CUBLAS_POINTER_MODE_HOST;
};

namespace gc2cl {
namespace blas {

// cuBLAS element type -> the type CLBlast's templates are instantiated for.
template <class T> struct ClType { using type = T; };
template <> struct ClType<cuComplex> { using type = std::complex<float>; };
template <> struct ClType<cuDoubleComplex> { using type = std::complex<double>; };
template <class T> using cl_t = typename ClType<T>::type;

// Same size and layout (real part first) by construction of cuComplex.h.
template <class T> cl_t<T> to_cl(const T& v) {
  static_assert(sizeof(T) == sizeof(cl_t<T>), "cuBLAS and CLBlast element types must match");
  cl_t<T> out;
  std::memcpy(static_cast<void*>(&out), &v, sizeof v);
  return out;
}

clblast::Transpose transpose(cublasOperation_t op);
clblast::Triangle triangle(cublasFillMode_t uplo);
clblast::Diagonal diagonal(cublasDiagType_t diag);
clblast::Side side(cublasSideMode_t s);
bool valid(cublasOperation_t op);

// A BLAS operand: the allocation's buffer and the offset in elements.
struct Operand {
  cl_mem buffer = nullptr;
  size_t offset = 0;
};

// One cuBLAS call: holds the runtime (LibraryCall) for its whole duration.
class BlasCall {
 public:
  BlasCall(cublasHandle_t handle, const char* name);
  // CUBLAS_STATUS_SUCCESS while nothing failed.
  cublasStatus_t status() const { return m_status; }
  bool ok() const { return m_status == CUBLAS_STATUS_SUCCESS; }
  cublasPointerMode_t pointer_mode() const { return m_handle->pointer_mode; }

  // Records the first failure (with its text for library_error_detail) and returns false.
  bool fail(cublasStatus_t status, const std::string& why);
  cublasStatus_t reject(cublasStatus_t status, const std::string& why) {
    fail(status, why);
    return m_status;
  }
  // n elements, increment inc (> 0) from `p`. n <= 0 is never resolved (cuBLAS returns early).
  bool vector(const void* p, int n, int inc, size_t elem, const char* what, Operand* out);
  // A rows x cols column-major matrix with leading dimension ld >= rows.
  bool matrix(const void* p, int rows, int cols, int ld, size_t elem, const char* what, Operand* out);
  // alpha / beta: by value in host pointer mode, read from device memory in device mode.
  template <class T> bool scalar(const T* p, const char* what, cl_t<T>* out) {
    if (!p) return fail(CUBLAS_STATUS_INVALID_VALUE, std::string(what) + " is null");
    T value;
    if (pointer_mode() == CUBLAS_POINTER_MODE_HOST) {
      value = *p;
    } else {
      DeviceRange r;
      if (!m_lib.resolve(p, sizeof(T), what, &r)) return fail(CUBLAS_STATUS_INVALID_VALUE, "");
      if (!m_lib.read(r, &value, sizeof(T))) return fail(CUBLAS_STATUS_EXECUTION_FAILED, "");
    }
    *out = to_cl(value);
    return true;
  }
  // Reductions (dot, nrm2, asum, i?amax) write into a scratch buffer of `bytes`; read_scratch
  // fetches it (blocking, in queue order) and store_result puts the final value where cuBLAS would:
  // host memory in host pointer mode, device memory in device mode. The round trip through the host
  // lets i?amax turn CLBlast's 0-based index into cuBLAS's 1-based one and lets the complex
  // nrm2/asum hand back only the real part CLBlast writes.
  bool scratch(size_t bytes, Operand* out);
  bool read_scratch(void* dst, size_t bytes);
  bool store_result(void* result, const void* value, size_t bytes);
  // Maps CLBlast's status; false on failure.
  bool check(clblast::StatusCode code);
  cl_command_queue* queue() { return m_lib.queue(); }
  LibraryCall& lib() { return m_lib; }
  ~BlasCall();

 private:
  LibraryCall m_lib;
  cublasHandle_t m_handle;
  const char* m_name;
  cublasStatus_t m_status = CUBLAS_STATUS_SUCCESS;
  cl_mem m_scratch = nullptr;
};

}  // namespace blas
}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_BLAS_CALL_H
