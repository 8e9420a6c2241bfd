// lapacke.h (gc2cl): the system's LAPACKE, plus the 64-bit-index calls MATLAB's own lapacke.h
// takes. GPU Coder code built against MATLAB's ILP64 LAPACK passes ptrdiff_t index arrays
// (`LAPACKE_dgeqp3(102, (ptrdiff_t)m, ..., &jpvt->data[0], ...)`), which Debian's 32-bit-index
// LAPACKE does not accept, and its ILP64 build has the same symbol names, so the two cannot be
// linked into one program. Each overload here copies the index array to lapack_int, makes the
// 32-bit call, and copies the indices back: exact for every size below 2^31. Both the translation
// and verify's reference see this header, so they call LAPACK alike.
#ifndef GC2CL_LAPACKE_SHIM_H
#define GC2CL_LAPACKE_SHIM_H

#include_next <lapacke.h>

#if defined(__cplusplus) && !defined(LAPACK_ILP64)
#include <cstddef>
#include <type_traits>
#include <vector>

namespace gc2cl_lapacke {
// A ptrdiff_t index array of n entries, seen as lapack_int for the length of one call.
class Indices {
 public:
  Indices(std::ptrdiff_t* p, lapack_int n) : m_p(p), m_v(n > 0 ? static_cast<std::size_t>(n) : 0) {
    for (std::size_t i = 0; i < m_v.size(); ++i) m_v[i] = static_cast<lapack_int>(m_p[i]);
  }
  ~Indices() {
    for (std::size_t i = 0; i < m_v.size(); ++i) m_p[i] = m_v[i];
  }
  Indices(const Indices&) = delete;
  Indices& operator=(const Indices&) = delete;
  lapack_int* data() { return m_v.empty() ? nullptr : m_v.data(); }

 private:
  std::ptrdiff_t* m_p;
  std::vector<lapack_int> m_v;
};
}  // namespace gc2cl_lapacke

static_assert(!std::is_same<lapack_int, std::ptrdiff_t>::value, "LAPACKE is 32-bit-index here");

// Real single and double precision: LU (getrf/getrs/gesv/getri), pivoted QR (geqp3), symmetric
// indefinite factorisation (sytrf).
#define GC2CL_LAPACKE_ILP64(T, p)                                                                       \
  inline lapack_int LAPACKE_##p##getrf(int layout, lapack_int m, lapack_int n, T* a, lapack_int lda,       \
                                       std::ptrdiff_t* ipiv) {                                            \
    gc2cl_lapacke::Indices i(ipiv, m < n ? m : n);                                                        \
    return LAPACKE_##p##getrf(layout, m, n, a, lda, i.data());                                            \
  }                                                                                                      \
  inline lapack_int LAPACKE_##p##getrs(int layout, char trans, lapack_int n, lapack_int nrhs, const T* a, \
                                       lapack_int lda, const std::ptrdiff_t* ipiv, T* b, lapack_int ldb) { \
    gc2cl_lapacke::Indices i(const_cast<std::ptrdiff_t*>(ipiv), n);                                      \
    return LAPACKE_##p##getrs(layout, trans, n, nrhs, a, lda, i.data(), b, ldb);                          \
  }                                                                                                      \
  inline lapack_int LAPACKE_##p##gesv(int layout, lapack_int n, lapack_int nrhs, T* a, lapack_int lda,     \
                                      std::ptrdiff_t* ipiv, T* b, lapack_int ldb) {                       \
    gc2cl_lapacke::Indices i(ipiv, n);                                                                    \
    return LAPACKE_##p##gesv(layout, n, nrhs, a, lda, i.data(), b, ldb);                                  \
  }                                                                                                      \
  inline lapack_int LAPACKE_##p##getri(int layout, lapack_int n, T* a, lapack_int lda,                    \
                                       const std::ptrdiff_t* ipiv) {                                      \
    gc2cl_lapacke::Indices i(const_cast<std::ptrdiff_t*>(ipiv), n);                                      \
    return LAPACKE_##p##getri(layout, n, a, lda, i.data());                                               \
  }                                                                                                      \
  inline lapack_int LAPACKE_##p##geqp3(int layout, lapack_int m, lapack_int n, T* a, lapack_int lda,       \
                                       std::ptrdiff_t* jpvt, T* tau) {                                    \
    gc2cl_lapacke::Indices j(jpvt, n);                                                                    \
    return LAPACKE_##p##geqp3(layout, m, n, a, lda, j.data(), tau);                                       \
  }                                                                                                      \
  inline lapack_int LAPACKE_##p##sytrf(int layout, char uplo, lapack_int n, T* a, lapack_int lda,          \
                                       std::ptrdiff_t* ipiv) {                                            \
    gc2cl_lapacke::Indices i(ipiv, n);                                                                    \
    return LAPACKE_##p##sytrf(layout, uplo, n, a, lda, i.data());                                         \
  }
GC2CL_LAPACKE_ILP64(float, s)
GC2CL_LAPACKE_ILP64(double, d)
#undef GC2CL_LAPACKE_ILP64

#endif  // __cplusplus && !LAPACK_ILP64
#endif  // GC2CL_LAPACKE_SHIM_H
