#include "blas_call.h"

#include <cstdint>

namespace gc2cl {
namespace blas {

clblast::Transpose transpose(cublasOperation_t op) {
  switch (op) {
    case CUBLAS_OP_T: return clblast::Transpose::kYes;
    case CUBLAS_OP_C: return clblast::Transpose::kConjugate;
    default: return clblast::Transpose::kNo;
  }
}
bool valid(cublasOperation_t op) { return op == CUBLAS_OP_N || op == CUBLAS_OP_T || op == CUBLAS_OP_C; }
clblast::Triangle triangle(cublasFillMode_t uplo) {
  return uplo == CUBLAS_FILL_MODE_UPPER ? clblast::Triangle::kUpper : clblast::Triangle::kLower;
}
clblast::Diagonal diagonal(cublasDiagType_t diag) {
  return diag == CUBLAS_DIAG_UNIT ? clblast::Diagonal::kUnit : clblast::Diagonal::kNonUnit;
}
clblast::Side side(cublasSideMode_t s) { return s == CUBLAS_SIDE_RIGHT ? clblast::Side::kRight : clblast::Side::kLeft; }

BlasCall::BlasCall(cublasHandle_t handle, const char* name) : m_handle(handle), m_name(name) {
  if (!handle) {
    fail(CUBLAS_STATUS_NOT_INITIALIZED, "the handle is null (cublasCreate was not called)");
  } else if (!m_lib.ok()) {
    m_status = CUBLAS_STATUS_NOT_INITIALIZED;  // LibraryCall recorded why
  }
}

BlasCall::~BlasCall() {
  if (m_scratch) clReleaseMemObject(m_scratch);
}

bool BlasCall::fail(cublasStatus_t status, const std::string& why) {
  if (m_status == CUBLAS_STATUS_SUCCESS) {
    m_status = status;
    if (!why.empty()) set_library_error(std::string(m_name) + ": " + why);
    else set_library_error(std::string(m_name) + ": " + library_error_detail());
  }
  return false;
}

namespace {
bool element_offset(size_t bytes, size_t elem, size_t* out) {
  if (bytes % elem != 0) return false;
  *out = bytes / elem;
  return true;
}
}  // namespace

bool BlasCall::vector(const void* p, int n, int inc, size_t elem, const char* what, Operand* out) {
  if (inc < 0) return fail(CUBLAS_STATUS_NOT_SUPPORTED, std::string(what) + ": negative increments are not supported");
  if (inc == 0) return fail(CUBLAS_STATUS_INVALID_VALUE, std::string(what) + ": increment 0");
  const size_t count = (static_cast<size_t>(n) - 1) * static_cast<size_t>(inc) + 1;
  DeviceRange r;
  if (!m_lib.resolve(p, count * elem, what, &r)) return fail(CUBLAS_STATUS_INVALID_VALUE, "");
  if (!element_offset(r.offset, elem, &out->offset))
    return fail(CUBLAS_STATUS_INVALID_VALUE, std::string(what) + " is not aligned to its element size");
  out->buffer = r.buffer;
  return true;
}

bool BlasCall::matrix(const void* p, int rows, int cols, int ld, size_t elem, const char* what, Operand* out) {
  if (ld < (rows > 1 ? rows : 1))
    return fail(CUBLAS_STATUS_INVALID_VALUE, std::string(what) + ": leading dimension below the row count");
  const size_t count =
      rows > 0 && cols > 0 ? (static_cast<size_t>(cols) - 1) * static_cast<size_t>(ld) + static_cast<size_t>(rows) : 0;
  DeviceRange r;
  if (!m_lib.resolve(p, count * elem, what, &r)) return fail(CUBLAS_STATUS_INVALID_VALUE, "");
  if (!element_offset(r.offset, elem, &out->offset))
    return fail(CUBLAS_STATUS_INVALID_VALUE, std::string(what) + " is not aligned to its element size");
  out->buffer = r.buffer;
  return true;
}

bool BlasCall::scratch(size_t bytes, Operand* out) {
  cl_int err = CL_SUCCESS;
  m_scratch = clCreateBuffer(m_lib.context(), CL_MEM_READ_WRITE, bytes, nullptr, &err);
  if (err != CL_SUCCESS) return fail(CUBLAS_STATUS_ALLOC_FAILED, "cannot create the result buffer");
  out->buffer = m_scratch;
  out->offset = 0;
  return true;
}

bool BlasCall::read_scratch(void* dst, size_t bytes) {
  // Blocking read on the same in-order queue as the reduction, so it has completed.
  if (clEnqueueReadBuffer(*queue(), m_scratch, CL_TRUE, 0, bytes, dst, 0, nullptr, nullptr) != CL_SUCCESS)
    return fail(CUBLAS_STATUS_EXECUTION_FAILED, "reading the result back failed");
  return true;
}

bool BlasCall::store_result(void* result, const void* value, size_t bytes) {
  if (!result) return fail(CUBLAS_STATUS_INVALID_VALUE, "the result pointer is null");
  if (pointer_mode() == CUBLAS_POINTER_MODE_HOST) {
    std::memcpy(result, value, bytes);
    return true;
  }
  DeviceRange r;
  if (!m_lib.resolve(result, bytes, "result", &r)) return fail(CUBLAS_STATUS_INVALID_VALUE, "");
  if (!m_lib.write(r, value, bytes)) return fail(CUBLAS_STATUS_EXECUTION_FAILED, "");
  return true;
}

bool BlasCall::check(clblast::StatusCode code) {
  const int c = static_cast<int>(code);
  if (code == clblast::StatusCode::kSuccess) return true;
  cublasStatus_t status = CUBLAS_STATUS_EXECUTION_FAILED;
  if (code == clblast::StatusCode::kTempBufferAllocFailure || code == clblast::StatusCode::kOpenCLOutOfResources ||
      code == clblast::StatusCode::kOpenCLOutOfHostMemory) {
    status = CUBLAS_STATUS_ALLOC_FAILED;
  } else if (code == clblast::StatusCode::kNotImplemented || code == clblast::StatusCode::kNoDoublePrecision ||
             code == clblast::StatusCode::kNoHalfPrecision) {
    status = CUBLAS_STATUS_NOT_SUPPORTED;
  } else if (c <= -1007 && c >= -1024) {
    status = CUBLAS_STATUS_INVALID_VALUE;  // the clBLAS-style argument errors
  }
  return fail(status, "CLBlast status " + std::to_string(c));
}

}  // namespace blas
}  // namespace gc2cl
