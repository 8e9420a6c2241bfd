// GPU Coder's MWSortWithIndexUtility.h (sort with index over Thrust) for gc2cl: MATLAB's
// [B, I] = sort(A, dim, 'ascend'|'descend') along one dimension, stable, NaN last when ascending
// and first when descending; I holds 1-based positions along that dimension. On OpenCL through
// gc2cl_thrust.h (Boost.Compute); in gc2cl verify's CPU reference, std::stable_sort per line.
//   thrustSortImplWithIndex(d_key, d_ind, numDims, dims, sortAlongDim, 'a'|'d', isRowMajor)
//   gpuSortImplWithIndex(d_key, d_ind, numDims, dims, sortAlongDim, isAscending, isRowMajor)
// sortAlongDim is 1-based, as MATLAB's; a dimension past numDims or of extent 1 leaves the keys
// and sets every index to 1.
#ifndef GC2CL_MW_SORT_WITH_INDEX_UTILITY_H
#define GC2CL_MW_SORT_WITH_INDEX_UTILITY_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "MWScanUtility.h"  // line_shape

namespace gc2cl {
namespace sort_detail {

template <class T>
bool is_nan(T v) {
  if constexpr (std::is_floating_point<T>::value) return std::isnan(v);
  return false;
}

// Sorts the lines (inner, len, outer: MWScanUtility.h's layout) of host memory in MATLAB's order,
// stable, with 1-based indices: the CPU reference's sort, and the runtime's on a CPU device.
template <class T>
void sort_lines_on_host(T* d_key, double* d_ind, std::int64_t inner, std::int64_t len, std::int64_t outer,
                        bool descending) {
  std::vector<std::int64_t> order(static_cast<std::size_t>(len));
  std::vector<T> keys(static_cast<std::size_t>(len));
  for (std::int64_t o = 0; o < outer; ++o)
    for (std::int64_t i = 0; i < inner; ++i) {
      T* base = d_key + o * len * inner + i;
      double* ind = d_ind + o * len * inner + i;
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
        const T x = base[a * inner], y = base[b * inner];
        return descending ? (is_nan(x) && !is_nan(y)) || x > y : (!is_nan(x) && is_nan(y)) || x < y;
      });
      for (std::int64_t k = 0; k < len; ++k) keys[static_cast<std::size_t>(k)] = base[order[static_cast<std::size_t>(k)] * inner];
      for (std::int64_t k = 0; k < len; ++k) {
        base[k * inner] = keys[static_cast<std::size_t>(k)];
        ind[k * inner] = static_cast<double>(order[static_cast<std::size_t>(k)] + 1);
      }
    }
}

template <class T>
void sort(T* d_key, double* d_ind, int numDims, const int* dims, int sortAlongDim, bool descending,
          bool row_major) {
  std::int64_t n = 1;
  for (int k = 0; k < numDims; ++k) n *= dims[k];
  const int dim = sortAlongDim - 1;
  if (n <= 0) return;
  std::int64_t inner, len, outer;
  gc2cl::scan_detail::line_shape(numDims, dims, dim, row_major, &inner, &len, &outer);
  if (dim < 0 || dim >= numDims || len == 1) {
    inner = n;  // every element its own line: keys stay, indices are 1
    len = 1;
    outer = 1;
  }
#ifdef GC2CL_CUDA_REFERENCE_H
  // The reference: device memory is host memory.
  sort_lines_on_host(d_key, d_ind, inner, len, outer, descending);
#else
  gc2cl::thrust_utils::sort_lines_with_index(d_key, gc2cl::thrust_utils::elem_of<T>(), d_ind, inner, len,
                                             outer, descending);
#endif
}

}  // namespace sort_detail
}  // namespace gc2cl

template <class T>
void thrustSortImplWithIndex(T* d_key, double* d_ind, int numDims, const int* dims, int sortAlongDim,
                             const char dir, bool isRowMajor) {
  gc2cl::sort_detail::sort(d_key, d_ind, numDims, dims, sortAlongDim, dir == 'd' || dir == 'D', isRowMajor);
}

template <class T>
void gpuSortImplWithIndex(T* d_key, double* d_ind, int numDims, const int* dims, int sortAlongDim,
                          bool isAscending, bool isRowMajor) {
  gc2cl::sort_detail::sort(d_key, d_ind, numDims, dims, sortAlongDim, !isAscending, isRowMajor);
}

#endif  // GC2CL_MW_SORT_WITH_INDEX_UTILITY_H
