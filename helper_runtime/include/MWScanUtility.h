// GPU Coder's MWScanUtility.h (cumulative sums over Thrust) for gc2cl: the same three entry
// points, on OpenCL through gc2cl_thrust.h (gc2cl::thrust) in a translation and as plain loops in
// gc2cl verify's CPU reference, both summing each line in index order.
//   mwCallThrustScan1D(d, rev, n)                          one line of n elements
//   mwCallThrustScanNDEdge(d, s, rev, n)                   n/s lines of s contiguous elements
//   mwCallThrustScanNDOther(d, numDims, dims, dim, rev, n, isRowMajor)
//                                                          along dimension `dim` (0-based)
#ifndef GC2CL_MW_SCAN_UTILITY_H
#define GC2CL_MW_SCAN_UTILITY_H

#include <cstdint>

#ifndef GC2CL_CUDA_REFERENCE_H
#include "gc2cl_thrust.h"
#endif

namespace gc2cl {
namespace scan_detail {

// The (inner, len, outer) of scanning dimension `dim` of a numDims-dimensional array.
inline void line_shape(int numDims, const int* dims, int dim, bool row_major, std::int64_t* inner,
                       std::int64_t* len, std::int64_t* outer) {
  *inner = 1;
  *outer = 1;
  *len = dim >= 0 && dim < numDims ? dims[dim] : 1;
  for (int k = 0; k < numDims; ++k) {
    const bool before = row_major ? k > dim : k < dim;  // the faster-varying dimensions
    if (k == dim) continue;
    (before ? *inner : *outer) *= dims[k];
  }
}

template <class T>
void scan(T* d_key, std::int64_t inner, std::int64_t len, std::int64_t outer, bool rev) {
  if (inner <= 0 || len <= 0 || outer <= 0) return;
#ifdef GC2CL_CUDA_REFERENCE_H
  // The reference: device memory is host memory.
  for (std::int64_t o = 0; o < outer; ++o)
    for (std::int64_t i = 0; i < inner; ++i) {
      T* base = d_key + o * len * inner + i;
      T acc = T(0);
      for (std::int64_t k = 0; k < len; ++k) {
        const std::int64_t at = (rev ? len - 1 - k : k) * inner;
        acc += base[at];
        base[at] = acc;
      }
    }
#else
  gc2cl::thrust_utils::scan_lines(d_key, gc2cl::thrust_utils::elem_of<T>(), inner, len, outer, rev);
#endif
}

}  // namespace scan_detail
}  // namespace gc2cl

template <class T>
void mwCallThrustScan1D(T* d_key, bool rev, int nelements) {
  gc2cl::scan_detail::scan(d_key, 1, nelements, 1, rev);
}

template <class T>
void mwCallThrustScanNDEdge(T* d_key, int s, bool rev, int nelements) {
  if (s > 0) gc2cl::scan_detail::scan(d_key, 1, s, nelements / s, rev);
}

template <class T>
void mwCallThrustScanNDOther(T* d_key, int numDims, const int* dims, int scanAlongDim, bool rev,
                             int nelements, bool isRowMajor) {
  std::int64_t inner, len, outer;
  gc2cl::scan_detail::line_shape(numDims, dims, scanAlongDim, isRowMajor, &inner, &len, &outer);
  (void)nelements;  // the product of dims, which give the layout
  gc2cl::scan_detail::scan(d_key, inner, len, outer, rev);
}

#endif  // GC2CL_MW_SCAN_UTILITY_H
