// cuBLAS level 1 (axpy, copy, swap, scal, dot, nrm2, asum, i?amax, i?amin) over CLBlast.
#include <cstdint>
#include <type_traits>

#include "blas_call.h"

namespace gc2cl {
namespace blas {
namespace {

template <class T> cublasStatus_t axpy(cublasHandle_t h, int n, const T* alpha, const T* x, int incx, T* y, int incy) {
  BlasCall call(h, "cublas?axpy");
  if (!call.ok() || n <= 0) return call.status();
  cl_t<T> a;
  Operand vx, vy;
  if (call.scalar(alpha, "alpha", &a) && call.vector(x, n, incx, sizeof(T), "x", &vx) &&
      call.vector(y, n, incy, sizeof(T), "y", &vy))
    call.check(clblast::Axpy<cl_t<T>>(n, a, vx.buffer, vx.offset, incx, vy.buffer, vy.offset, incy, call.queue()));
  return call.status();
}

template <class T> cublasStatus_t copy(cublasHandle_t h, int n, const T* x, int incx, T* y, int incy) {
  BlasCall call(h, "cublas?copy");
  if (!call.ok() || n <= 0) return call.status();
  Operand vx, vy;
  if (call.vector(x, n, incx, sizeof(T), "x", &vx) && call.vector(y, n, incy, sizeof(T), "y", &vy))
    call.check(clblast::Copy<cl_t<T>>(n, vx.buffer, vx.offset, incx, vy.buffer, vy.offset, incy, call.queue()));
  return call.status();
}

template <class T> cublasStatus_t swap(cublasHandle_t h, int n, T* x, int incx, T* y, int incy) {
  BlasCall call(h, "cublas?swap");
  if (!call.ok() || n <= 0) return call.status();
  Operand vx, vy;
  if (call.vector(x, n, incx, sizeof(T), "x", &vx) && call.vector(y, n, incy, sizeof(T), "y", &vy))
    call.check(clblast::Swap<cl_t<T>>(n, vx.buffer, vx.offset, incx, vy.buffer, vy.offset, incy, call.queue()));
  return call.status();
}

template <class T> cublasStatus_t scal(cublasHandle_t h, int n, const T* alpha, T* x, int incx) {
  BlasCall call(h, "cublas?scal");
  if (!call.ok() || n <= 0 || incx <= 0) return call.status();  // cuBLAS does nothing then
  cl_t<T> a;
  Operand vx;
  if (call.scalar(alpha, "alpha", &a) && call.vector(x, n, incx, sizeof(T), "x", &vx))
    call.check(clblast::Scal<cl_t<T>>(n, a, vx.buffer, vx.offset, incx, call.queue()));
  return call.status();
}

enum class Conjugate { no, yes };

template <class T> cublasStatus_t dot(cublasHandle_t h, int n, const T* x, int incx, const T* y, int incy, T* result,
                                      Conjugate conj) {
  BlasCall call(h, "cublas?dot");
  if (!call.ok()) return call.status();
  T value{};
  if (n > 0) {
    Operand vx, vy, out;
    if (!call.vector(x, n, incx, sizeof(T), "x", &vx) || !call.vector(y, n, incy, sizeof(T), "y", &vy) ||
        !call.scratch(sizeof(T), &out))
      return call.status();
    clblast::StatusCode code;
    if constexpr (std::is_same_v<T, cl_t<T>>) {
      code = clblast::Dot<T>(n, out.buffer, 0, vx.buffer, vx.offset, incx, vy.buffer, vy.offset, incy, call.queue());
    } else if (conj == Conjugate::yes) {
      code = clblast::Dotc<cl_t<T>>(n, out.buffer, 0, vx.buffer, vx.offset, incx, vy.buffer, vy.offset, incy,
                                     call.queue());
    } else {
      code = clblast::Dotu<cl_t<T>>(n, out.buffer, 0, vx.buffer, vx.offset, incx, vy.buffer, vy.offset, incy,
                                     call.queue());
    }
    if (!call.check(code) || !call.read_scratch(&value, sizeof value)) return call.status();
  }
  call.store_result(result, &value, sizeof value);
  return call.status();
}

enum class Reduction { nrm2, asum };

// R is the real type of T; complex inputs give a real result (CLBlast writes it as the real part
// of a complex value).
template <class T, class R> cublasStatus_t reduce(cublasHandle_t h, int n, const T* x, int incx, R* result,
                                                  Reduction what) {
  BlasCall call(h, what == Reduction::nrm2 ? "cublas?nrm2" : "cublas?asum");
  if (!call.ok()) return call.status();
  R value{};
  if (n > 0 && incx > 0) {
    Operand vx, out;
    if (!call.vector(x, n, incx, sizeof(T), "x", &vx) || !call.scratch(sizeof(T), &out)) return call.status();
    const clblast::StatusCode code =
        what == Reduction::nrm2 ? clblast::Nrm2<cl_t<T>>(n, out.buffer, 0, vx.buffer, vx.offset, incx, call.queue())
                                : clblast::Asum<cl_t<T>>(n, out.buffer, 0, vx.buffer, vx.offset, incx, call.queue());
    T full{};
    if (!call.check(code) || !call.read_scratch(&full, sizeof full)) return call.status();
    std::memcpy(&value, &full, sizeof value);  // the real part comes first
  }
  call.store_result(result, &value, sizeof value);
  return call.status();
}

enum class Extreme { max, min };

template <class T> cublasStatus_t iamax(cublasHandle_t h, int n, const T* x, int incx, int* result, Extreme which) {
  BlasCall call(h, which == Extreme::max ? "cublasI?amax" : "cublasI?amin");
  if (!call.ok()) return call.status();
  int value = 0;  // cuBLAS's answer for n <= 0 or incx <= 0
  if (n > 0 && incx > 0) {
    Operand vx, out;
    if (!call.vector(x, n, incx, sizeof(T), "x", &vx) || !call.scratch(sizeof(uint32_t), &out)) return call.status();
    const clblast::StatusCode code =
        which == Extreme::max ? clblast::Amax<cl_t<T>>(n, out.buffer, 0, vx.buffer, vx.offset, incx, call.queue())
                              : clblast::Amin<cl_t<T>>(n, out.buffer, 0, vx.buffer, vx.offset, incx, call.queue());
    uint32_t index = 0;
    if (!call.check(code) || !call.read_scratch(&index, sizeof index)) return call.status();
    // CLBlast answers the position in the buffer (x_offset + i * incx, 0-based); cuBLAS answers
    // the 1-based element number i + 1, like Fortran BLAS.
    value = static_cast<int>((index - vx.offset) / static_cast<size_t>(incx)) + 1;
  }
  call.store_result(result, &value, sizeof value);
  return call.status();
}

}  // namespace
}  // namespace blas
}  // namespace gc2cl

using namespace gc2cl::blas;

#define GC2CL_BLAS_L1(P, p, T)                                                                           \
  cublasStatus_t cublas##P##axpy(cublasHandle_t h, int n, const T* alpha, const T* x, int incx, T* y,   \
                                 int incy) {                                                            \
    return axpy(h, n, alpha, x, incx, y, incy);                                                         \
  }                                                                                                     \
  cublasStatus_t cublas##P##copy(cublasHandle_t h, int n, const T* x, int incx, T* y, int incy) {      \
    return copy(h, n, x, incx, y, incy);                                                                \
  }                                                                                                     \
  cublasStatus_t cublas##P##swap(cublasHandle_t h, int n, T* x, int incx, T* y, int incy) {            \
    return swap(h, n, x, incx, y, incy);                                                                \
  }                                                                                                     \
  cublasStatus_t cublas##P##scal(cublasHandle_t h, int n, const T* alpha, T* x, int incx) {            \
    return scal(h, n, alpha, x, incx);                                                                  \
  }                                                                                                     \
  cublasStatus_t cublasI##p##amax(cublasHandle_t h, int n, const T* x, int incx, int* result) {        \
    return iamax(h, n, x, incx, result, Extreme::max);                                                  \
  }                                                                                                     \
  cublasStatus_t cublasI##p##amin(cublasHandle_t h, int n, const T* x, int incx, int* result) {        \
    return iamax(h, n, x, incx, result, Extreme::min);                                                  \
  }
GC2CL_BLAS_L1(S, s, float)
GC2CL_BLAS_L1(D, d, double)
GC2CL_BLAS_L1(C, c, cuComplex)
GC2CL_BLAS_L1(Z, z, cuDoubleComplex)
#undef GC2CL_BLAS_L1

cublasStatus_t cublasSdot(cublasHandle_t h, int n, const float* x, int incx, const float* y, int incy, float* r) {
  return dot(h, n, x, incx, y, incy, r, Conjugate::no);
}
cublasStatus_t cublasDdot(cublasHandle_t h, int n, const double* x, int incx, const double* y, int incy, double* r) {
  return dot(h, n, x, incx, y, incy, r, Conjugate::no);
}
cublasStatus_t cublasCdotu(cublasHandle_t h, int n, const cuComplex* x, int incx, const cuComplex* y, int incy,
                           cuComplex* r) {
  return dot(h, n, x, incx, y, incy, r, Conjugate::no);
}
cublasStatus_t cublasCdotc(cublasHandle_t h, int n, const cuComplex* x, int incx, const cuComplex* y, int incy,
                           cuComplex* r) {
  return dot(h, n, x, incx, y, incy, r, Conjugate::yes);
}
cublasStatus_t cublasZdotu(cublasHandle_t h, int n, const cuDoubleComplex* x, int incx, const cuDoubleComplex* y,
                           int incy, cuDoubleComplex* r) {
  return dot(h, n, x, incx, y, incy, r, Conjugate::no);
}
cublasStatus_t cublasZdotc(cublasHandle_t h, int n, const cuDoubleComplex* x, int incx, const cuDoubleComplex* y,
                           int incy, cuDoubleComplex* r) {
  return dot(h, n, x, incx, y, incy, r, Conjugate::yes);
}
cublasStatus_t cublasSnrm2(cublasHandle_t h, int n, const float* x, int incx, float* r) {
  return reduce(h, n, x, incx, r, Reduction::nrm2);
}
cublasStatus_t cublasDnrm2(cublasHandle_t h, int n, const double* x, int incx, double* r) {
  return reduce(h, n, x, incx, r, Reduction::nrm2);
}
cublasStatus_t cublasScnrm2(cublasHandle_t h, int n, const cuComplex* x, int incx, float* r) {
  return reduce(h, n, x, incx, r, Reduction::nrm2);
}
cublasStatus_t cublasDznrm2(cublasHandle_t h, int n, const cuDoubleComplex* x, int incx, double* r) {
  return reduce(h, n, x, incx, r, Reduction::nrm2);
}
cublasStatus_t cublasSasum(cublasHandle_t h, int n, const float* x, int incx, float* r) {
  return reduce(h, n, x, incx, r, Reduction::asum);
}
cublasStatus_t cublasDasum(cublasHandle_t h, int n, const double* x, int incx, double* r) {
  return reduce(h, n, x, incx, r, Reduction::asum);
}
cublasStatus_t cublasScasum(cublasHandle_t h, int n, const cuComplex* x, int incx, float* r) {
  return reduce(h, n, x, incx, r, Reduction::asum);
}
cublasStatus_t cublasDzasum(cublasHandle_t h, int n, const cuDoubleComplex* x, int incx, double* r) {
  return reduce(h, n, x, incx, r, Reduction::asum);
}
