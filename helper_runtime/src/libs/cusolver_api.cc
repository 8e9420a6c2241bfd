// The cusolverDn entry points: handles, error names, argument checks in cuSOLVER's terms, the
// _bufferSize answers and the workspace they promise, then the call goes to the backend
// (solver_backend.h).
#include <new>
#include <string>
#include <type_traits>

#include "library_bridge.h"
#include "solver_backend.h"

struct cusolverDnContext {
  int unused = 0;
};

using gc2cl::solver::dense_solver_backend;
using gc2cl::solver::Precision;
using gc2cl::solver::Routine;

namespace {

cusolverStatus_t invalid(const char* routine, const std::string& why) {
  gc2cl::set_library_error(std::string(routine) + ": " + why);
  return CUSOLVER_STATUS_INVALID_VALUE;
}

int at_least_1(int v) { return v > 1 ? v : 1; }

// The checks every routine shares; an empty string when all hold.
std::string check_dims(int m, int n, int lda, int rows) {
  if (m < 0 || n < 0) return "negative dimension";
  if (lda < at_least_1(rows)) return "leading dimension below max(1, rows)";
  return "";
}

bool valid_op(cublasOperation_t op) { return op == CUBLAS_OP_N || op == CUBLAS_OP_T || op == CUBLAS_OP_C; }
bool valid_uplo(cublasFillMode_t u) { return u == CUBLAS_FILL_MODE_LOWER || u == CUBLAS_FILL_MODE_UPPER; }
bool valid_side(cublasSideMode_t s) { return s == CUBLAS_SIDE_LEFT || s == CUBLAS_SIDE_RIGHT; }

template <class T> constexpr Precision precision() {
  if constexpr (std::is_same_v<T, float>) return Precision::single;
  else if constexpr (std::is_same_v<T, double>) return Precision::double_;
  else if constexpr (std::is_same_v<T, cuComplex>) return Precision::complex_single;
  else return Precision::complex_double;
}
template <class T> constexpr bool is_complex() {
  return std::is_same_v<T, cuComplex> || std::is_same_v<T, cuDoubleComplex>;
}

// The workspace the backend promised: Lwork (where the routine takes one) and the buffer itself
// must cover it.
cusolverStatus_t check_workspace(const char* routine, Routine r, Precision p, int m, int n, const void* work,
                                 int lwork) {
  const int need = dense_solver_backend().workspace_elements(r, p, m, n);
  if (lwork < need) return invalid(routine, "Lwork " + std::to_string(lwork) + " is below the " + std::to_string(need) +
                                                " elements _bufferSize answers");
  if (!gc2cl::is_device_pointer(work))
    return invalid(routine, "the workspace is not a device pointer (allocate it with cudaMalloc)");
  return CUSOLVER_STATUS_SUCCESS;
}

template <class T> cusolverStatus_t buffer_size(cusolverDnHandle_t h, Routine r, int m, int n, int* lwork) {
  if (!h) return CUSOLVER_STATUS_NOT_INITIALIZED;
  if (!lwork) return invalid("cusolverDn?_bufferSize", "Lwork is null");
  *lwork = dense_solver_backend().workspace_elements(r, precision<T>(), m, n);
  return CUSOLVER_STATUS_SUCCESS;
}

template <class T> cusolverStatus_t getrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, T* work, int* ipiv,
                                          int* info) {
  if (!h) return CUSOLVER_STATUS_NOT_INITIALIZED;
  const std::string bad = check_dims(m, n, lda, m);
  if (!bad.empty()) return invalid("cusolverDn?getrf", bad);
  if (!ipiv) {
    gc2cl::set_library_error("cusolverDn?getrf: devIpiv == nullptr (no pivoting) is not supported");
    return CUSOLVER_STATUS_NOT_SUPPORTED;
  }
  const Precision p = precision<T>();
  const int need = dense_solver_backend().workspace_elements(Routine::getrf, p, m, n);
  const cusolverStatus_t w = check_workspace("cusolverDn?getrf", Routine::getrf, p, m, n, work, need);
  return w != CUSOLVER_STATUS_SUCCESS ? w : dense_solver_backend().getrf(p, m, n, A, lda, ipiv, info);
}

template <class T> cusolverStatus_t getrs(cusolverDnHandle_t h, cublasOperation_t trans, int n, int nrhs, const T* A,
                                          int lda, const int* ipiv, T* B, int ldb, int* info) {
  if (!h) return CUSOLVER_STATUS_NOT_INITIALIZED;
  std::string bad = check_dims(n, nrhs, lda, n);
  if (bad.empty() && ldb < at_least_1(n)) bad = "ldb below max(1, n)";
  if (bad.empty() && !valid_op(trans)) bad = "trans is not CUBLAS_OP_N/T/C";
  if (!bad.empty()) return invalid("cusolverDn?getrs", bad);
  return dense_solver_backend().getrs(precision<T>(), trans, n, nrhs, A, lda, ipiv, B, ldb, info);
}

template <class T> cusolverStatus_t potrf(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, T* A, int lda, T* work,
                                          int lwork, int* info) {
  if (!h) return CUSOLVER_STATUS_NOT_INITIALIZED;
  std::string bad = check_dims(n, n, lda, n);
  if (bad.empty() && !valid_uplo(uplo)) bad = "uplo is not CUBLAS_FILL_MODE_LOWER/UPPER";
  if (!bad.empty()) return invalid("cusolverDn?potrf", bad);
  const cusolverStatus_t w = check_workspace("cusolverDn?potrf", Routine::potrf, precision<T>(), n, n, work, lwork);
  return w != CUSOLVER_STATUS_SUCCESS ? w : dense_solver_backend().potrf(precision<T>(), uplo, n, A, lda, info);
}

template <class T> cusolverStatus_t potrs(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, int nrhs, const T* A,
                                          int lda, T* B, int ldb, int* info) {
  if (!h) return CUSOLVER_STATUS_NOT_INITIALIZED;
  std::string bad = check_dims(n, nrhs, lda, n);
  if (bad.empty() && ldb < at_least_1(n)) bad = "ldb below max(1, n)";
  if (bad.empty() && !valid_uplo(uplo)) bad = "uplo is not CUBLAS_FILL_MODE_LOWER/UPPER";
  if (!bad.empty()) return invalid("cusolverDn?potrs", bad);
  return dense_solver_backend().potrs(precision<T>(), uplo, n, nrhs, A, lda, B, ldb, info);
}

template <class T> cusolverStatus_t geqrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, T* tau, T* work,
                                          int lwork, int* info) {
  if (!h) return CUSOLVER_STATUS_NOT_INITIALIZED;
  const std::string bad = check_dims(m, n, lda, m);
  if (!bad.empty()) return invalid("cusolverDn?geqrf", bad);
  const cusolverStatus_t w = check_workspace("cusolverDn?geqrf", Routine::geqrf, precision<T>(), m, n, work, lwork);
  return w != CUSOLVER_STATUS_SUCCESS ? w : dense_solver_backend().geqrf(precision<T>(), m, n, A, lda, tau, info);
}

template <class T> cusolverStatus_t ormqr(cusolverDnHandle_t h, cublasSideMode_t side, cublasOperation_t trans, int m,
                                          int n, int k, const T* A, int lda, const T* tau, T* C, int ldc, T* work,
                                          int lwork, int* info) {
  if (!h) return CUSOLVER_STATUS_NOT_INITIALIZED;
  const int order = side == CUBLAS_SIDE_LEFT ? m : n;
  std::string bad = check_dims(m, n, lda, order);
  if (bad.empty() && (k < 0 || k > order)) bad = "k outside [0, rows of Q]";
  if (bad.empty() && ldc < at_least_1(m)) bad = "ldc below max(1, m)";
  const cublasOperation_t adjoint = is_complex<T>() ? CUBLAS_OP_C : CUBLAS_OP_T;
  if (bad.empty() && (!valid_side(side) || (trans != CUBLAS_OP_N && trans != adjoint)))
    bad = "side or trans invalid (ormqr takes CUBLAS_OP_N or CUBLAS_OP_T, unmqr CUBLAS_OP_N or CUBLAS_OP_C)";
  if (!bad.empty()) return invalid("cusolverDn?ormqr", bad);
  const cusolverStatus_t w = check_workspace("cusolverDn?ormqr", Routine::ormqr, precision<T>(), m, n, work, lwork);
  return w != CUSOLVER_STATUS_SUCCESS
             ? w
             : dense_solver_backend().ormqr(precision<T>(), side, trans, m, n, k, A, lda, tau, C, ldc, info);
}

}  // namespace

cusolverStatus_t cusolverDnCreate(cusolverDnHandle_t* handle) {
  if (!handle) return CUSOLVER_STATUS_INVALID_VALUE;
  *handle = nullptr;
  {
    gc2cl::LibraryCall call;  // initialises the runtime, as cuSOLVER initialises CUDA
    if (!call.ok()) return CUSOLVER_STATUS_NOT_INITIALIZED;
  }
  *handle = new (std::nothrow) cusolverDnContext();
  return *handle ? CUSOLVER_STATUS_SUCCESS : CUSOLVER_STATUS_ALLOC_FAILED;
}

cusolverStatus_t cusolverDnDestroy(cusolverDnHandle_t handle) {
  if (!handle) return CUSOLVER_STATUS_NOT_INITIALIZED;
  delete handle;
  return CUSOLVER_STATUS_SUCCESS;
}

void cusolverGetErrorName(cusolverStatus_t status, const char** name) {
  if (!name) return;
  switch (status) {
    case CUSOLVER_STATUS_SUCCESS: *name = "CUSOLVER_STATUS_SUCCESS"; return;
    case CUSOLVER_STATUS_NOT_INITIALIZED: *name = "CUSOLVER_STATUS_NOT_INITIALIZED"; return;
    case CUSOLVER_STATUS_ALLOC_FAILED: *name = "CUSOLVER_STATUS_ALLOC_FAILED"; return;
    case CUSOLVER_STATUS_INVALID_VALUE: *name = "CUSOLVER_STATUS_INVALID_VALUE"; return;
    case CUSOLVER_STATUS_ARCH_MISMATCH: *name = "CUSOLVER_STATUS_ARCH_MISMATCH"; return;
    case CUSOLVER_STATUS_MAPPING_ERROR: *name = "CUSOLVER_STATUS_MAPPING_ERROR"; return;
    case CUSOLVER_STATUS_EXECUTION_FAILED: *name = "CUSOLVER_STATUS_EXECUTION_FAILED"; return;
    case CUSOLVER_STATUS_INTERNAL_ERROR: *name = "CUSOLVER_STATUS_INTERNAL_ERROR"; return;
    case CUSOLVER_STATUS_MATRIX_TYPE_NOT_SUPPORTED: *name = "CUSOLVER_STATUS_MATRIX_TYPE_NOT_SUPPORTED"; return;
    case CUSOLVER_STATUS_NOT_SUPPORTED: *name = "CUSOLVER_STATUS_NOT_SUPPORTED"; return;
  }
  *name = "CUSOLVER_STATUS_UNKNOWN";
}

void cusolverGetErrorString(cusolverStatus_t status, const char** text) {
  if (!text) return;
  const char* detail = gc2cl::library_error_detail();
  *text = status == CUSOLVER_STATUS_SUCCESS ? "success" : (*detail ? detail : "cuSOLVER error");
}

#define GC2CL_SOLVER_DN(P, T, Q)                                                                             \
  cusolverStatus_t cusolverDn##P##getrf_bufferSize(cusolverDnHandle_t h, int m, int n, T*, int, int* Lwork) { \
    return buffer_size<T>(h, Routine::getrf, m, n, Lwork);                                                  \
  }                                                                                                         \
  cusolverStatus_t cusolverDn##P##getrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, T* Workspace,    \
                                        int* devIpiv, int* devInfo) {                                       \
    return getrf(h, m, n, A, lda, Workspace, devIpiv, devInfo);                                             \
  }                                                                                                         \
  cusolverStatus_t cusolverDn##P##getrs(cusolverDnHandle_t h, cublasOperation_t trans, int n, int nrhs,     \
                                        const T* A, int lda, const int* devIpiv, T* B, int ldb,             \
                                        int* devInfo) {                                                     \
    return getrs(h, trans, n, nrhs, A, lda, devIpiv, B, ldb, devInfo);                                      \
  }                                                                                                         \
  cusolverStatus_t cusolverDn##P##potrf_bufferSize(cusolverDnHandle_t h, cublasFillMode_t, int n, T*, int,  \
                                                   int* Lwork) {                                            \
    return buffer_size<T>(h, Routine::potrf, n, n, Lwork);                                                  \
  }                                                                                                         \
  cusolverStatus_t cusolverDn##P##potrf(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, T* A, int lda,  \
                                        T* Workspace, int Lwork, int* devInfo) {                            \
    return potrf(h, uplo, n, A, lda, Workspace, Lwork, devInfo);                                            \
  }                                                                                                         \
  cusolverStatus_t cusolverDn##P##potrs(cusolverDnHandle_t h, cublasFillMode_t uplo, int n, int nrhs,       \
                                        const T* A, int lda, T* B, int ldb, int* devInfo) {                 \
    return potrs(h, uplo, n, nrhs, A, lda, B, ldb, devInfo);                                                \
  }                                                                                                         \
  cusolverStatus_t cusolverDn##P##geqrf_bufferSize(cusolverDnHandle_t h, int m, int n, T*, int, int* Lwork) { \
    return buffer_size<T>(h, Routine::geqrf, m, n, Lwork);                                                  \
  }                                                                                                         \
  cusolverStatus_t cusolverDn##P##geqrf(cusolverDnHandle_t h, int m, int n, T* A, int lda, T* TAU,          \
                                        T* Workspace, int Lwork, int* devInfo) {                            \
    return geqrf(h, m, n, A, lda, TAU, Workspace, Lwork, devInfo);                                          \
  }                                                                                                         \
  cusolverStatus_t cusolverDn##P##Q##_bufferSize(cusolverDnHandle_t h, cublasSideMode_t, cublasOperation_t, \
                                                   int m, int n, int, const T*, int, const T*, const T*, int, \
                                                   int* lwork) {                                            \
    return buffer_size<T>(h, Routine::ormqr, m, n, lwork);                                                  \
  }                                                                                                         \
  cusolverStatus_t cusolverDn##P##Q(cusolverDnHandle_t h, cublasSideMode_t side, cublasOperation_t trans, \
                                        int m, int n, int k, const T* A, int lda, const T* tau, T* C, int ldc, \
                                        T* work, int lwork, int* devInfo) {                                 \
    return ormqr(h, side, trans, m, n, k, A, lda, tau, C, ldc, work, lwork, devInfo);                       \
  }
GC2CL_SOLVER_DN(S, float, ormqr)
GC2CL_SOLVER_DN(D, double, ormqr)
GC2CL_SOLVER_DN(C, cuComplex, unmqr)
GC2CL_SOLVER_DN(Z, cuDoubleComplex, unmqr)
#undef GC2CL_SOLVER_DN
