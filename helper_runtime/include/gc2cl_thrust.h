// GPU Coder's Thrust-backed utilities on OpenCL (MWScanUtility.h's inclusive scans along a
// dimension, MWSortWithIndexUtility.h's sorts with index): what helper_runtime's headers call. Device pointers are
// resolved through the pointer table and the work is enqueued on the runtime's stream, so it keeps
// CUDA's order with launches and copies. Failures are recorded for cudaGetLastError().
#ifndef GC2CL_THRUST_H
#define GC2CL_THRUST_H

#include <cstddef>
#include <cstdint>

namespace gc2cl {
namespace thrust_utils {

enum class Elem { F64, F32, I8, U8, I16, U16, I32, U32, I64, U64 };

template <class T> constexpr Elem elem_of();
template <> constexpr Elem elem_of<double>() { return Elem::F64; }
template <> constexpr Elem elem_of<float>() { return Elem::F32; }
template <> constexpr Elem elem_of<std::int8_t>() { return Elem::I8; }
template <> constexpr Elem elem_of<std::uint8_t>() { return Elem::U8; }
template <> constexpr Elem elem_of<std::int16_t>() { return Elem::I16; }
template <> constexpr Elem elem_of<std::uint16_t>() { return Elem::U16; }
template <> constexpr Elem elem_of<std::int32_t>() { return Elem::I32; }
template <> constexpr Elem elem_of<std::uint32_t>() { return Elem::U32; }
template <> constexpr Elem elem_of<std::int64_t>() { return Elem::I64; }
template <> constexpr Elem elem_of<std::uint64_t>() { return Elem::U64; }

constexpr std::size_t elem_bytes(Elem e) {
  return e == Elem::F64 || e == Elem::I64 || e == Elem::U64   ? 8
         : e == Elem::F32 || e == Elem::I32 || e == Elem::U32 ? 4
         : e == Elem::I16 || e == Elem::U16                   ? 2
                                                              : 1;
}

// In-place inclusive sums of the `inner * outer` lines of `len` elements each: line (i, o) is
// data[o*len*inner + k*inner + i], k = 0 .. len-1 (k = len-1 .. 0 when `reverse`), the layout of
// scanning one dimension of a column-major array. Summation order: each line in index order,
// one addition per element, as a sequential cumsum (so integers are exact, and floating-point
// results are those of the CPU loop). With Boost.Compute and GC2CL_SCAN=boost, a single line is
// scanned by boost::compute::inclusive_scan instead (its work-group tree order).
void scan_lines(void* data, Elem elem, std::int64_t inner, std::int64_t len, std::int64_t outer,
                bool reverse);

// Sorts each line (same layout) in place, stably, ascending or descending as MATLAB's sort: NaN
// last when ascending, first when descending; `index` (doubles, same layout) receives each
// element's 1-based position in its line before the sort. Over Boost.Compute's
// stable_sort_by_key (all elements by value, then by line, both stable) on GPUs and
// accelerators; a host round trip on a CPU device (measured faster on PoCL); GC2CL_SORT=boost or
// =host forces one.
void sort_lines_with_index(void* keys, Elem elem, double* index, std::int64_t inner, std::int64_t len,
                           std::int64_t outer, bool descending);

}  // namespace thrust_utils
}  // namespace gc2cl

#endif  // GC2CL_THRUST_H
