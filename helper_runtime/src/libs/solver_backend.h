// The seam between the cusolverDn entry points (argument checks, handles, workspace sizes) and the
// code that factors: DenseSolverBackend takes the device operands exactly as cuSOLVER does, minus
// the workspace. Today's backend is host LAPACKE over the device data (solver_lapacke.cc); a
// device solver (an OpenCL LU/QR) would implement the same interface and be returned by
// dense_solver_backend() instead.
#ifndef GC2CL_RUNTIME_SOLVER_BACKEND_H
#define GC2CL_RUNTIME_SOLVER_BACKEND_H

#include "cusolverDn.h"

namespace gc2cl {
namespace solver {

enum class Precision { single, double_, complex_single, complex_double };
enum class Routine { getrf, potrf, geqrf, ormqr };

inline size_t element_size(Precision p) {
  switch (p) {
    case Precision::single: return sizeof(float);
    case Precision::double_: return sizeof(double);
    case Precision::complex_single: return 2 * sizeof(float);
    case Precision::complex_double: return 2 * sizeof(double);
  }
  return sizeof(double);
}

// Arguments have been checked (dimensions, leading dimensions, enums) before any call; pointers
// are device addresses the backend resolves itself. Each call writes devInfo like cuSOLVER: 0,
// or the order of the failing pivot / minor.
class DenseSolverBackend {
 public:
  virtual ~DenseSolverBackend() = default;
  // Device workspace, in elements, that `routine` needs for these sizes (at least 1).
  virtual int workspace_elements(Routine routine, Precision p, int m, int n) const = 0;
  virtual cusolverStatus_t getrf(Precision p, int m, int n, void* A, int lda, int* ipiv, int* info) = 0;
  virtual cusolverStatus_t getrs(Precision p, cublasOperation_t trans, int n, int nrhs, const void* A, int lda,
                                 const int* ipiv, void* B, int ldb, int* info) = 0;
  virtual cusolverStatus_t potrf(Precision p, cublasFillMode_t uplo, int n, void* A, int lda, int* info) = 0;
  virtual cusolverStatus_t potrs(Precision p, cublasFillMode_t uplo, int n, int nrhs, const void* A, int lda,
                                 void* B, int ldb, int* info) = 0;
  virtual cusolverStatus_t geqrf(Precision p, int m, int n, void* A, int lda, void* tau, int* info) = 0;
  // ormqr for real precisions, unmqr for complex ones (trans CUBLAS_OP_C there).
  virtual cusolverStatus_t ormqr(Precision p, cublasSideMode_t side, cublasOperation_t trans, int m, int n, int k,
                                 const void* A, int lda, const void* tau, void* C, int ldc, int* info) = 0;
};

// The backend in use (process-wide).
DenseSolverBackend& dense_solver_backend();

}  // namespace solver
}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_SOLVER_BACKEND_H
