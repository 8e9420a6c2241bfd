// gc2cl::thrust_utils::sort_lines_with_index (gc2cl_thrust.h): GPU Coder's Thrust sort-with-index.
// On a GPU or accelerator, over Boost.Compute: a segmented stable sort from two global stable
// sorts (every element by value, carrying its position; then by line, stable, so each line stays
// sorted) and one scatter kernel that writes keys and 1-based indices back in the array's layout.
// On a CPU device (PoCL), a host round trip, measured faster there. Both in MATLAB's order.
#include "gc2cl_thrust.h"

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "MWSortWithIndexUtility.h"  // sort_lines_on_host, shared with the CPU reference
#include "error_state.h"
#include "gc2cl_library_detail.h"
#include "library_bridge.h"

#if __has_include(<boost/compute/algorithm/stable_sort_by_key.hpp>)
#define GC2CL_HAVE_BOOST_COMPUTE 1
#include <boost/compute/algorithm/copy.hpp>
#include <boost/compute/algorithm/iota.hpp>
#include <boost/compute/algorithm/stable_sort_by_key.hpp>
#include <boost/compute/algorithm/transform.hpp>
#include <boost/compute/closure.hpp>
#include <boost/compute/command_queue.hpp>
#include <boost/compute/container/vector.hpp>
#include <boost/compute/function.hpp>
#include <boost/compute/iterator/buffer_iterator.hpp>
#include <boost/compute/kernel.hpp>
#include <boost/compute/program.hpp>
#include <boost/compute/type_traits/type_name.hpp>
#include <boost/compute/utility/program_cache.hpp>
#endif

namespace gc2cl {
namespace thrust_utils {
namespace {

#ifdef GC2CL_HAVE_BOOST_COMPUTE
namespace bc = boost::compute;

const char* k_scatter_source = R"CL(
#ifdef GC2CL_FP64
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#endif
__kernel void gc2cl_sort_scatter(__global const T *original, __global const int *perm,
                                 __global T *keys, ulong k0, __global double *index, ulong i0,
                                 long inner, long len, long n)
{
  const long j = (long)get_global_id(0);
  if (j >= n) return;
  const long line = j / len, rank = j % len;
  const long dest = (line / inner) * len * inner + rank * inner + line % inner;
  const int p = perm[j];
  keys[k0 + dest] = original[p];
  index[i0 + dest] = (double)((p % (len * inner)) / inner + 1);
}
)CL";

template <class T>
std::string less_source(bool descending) {
  const std::string t = bc::type_name<T>();
  const bool fp = std::is_floating_point<T>::value;
  // MATLAB's order: NaN after every number ascending, before every number descending.
  std::string body;
  if (fp && descending) body = "return (isnan(a) && !isnan(b)) || a > b;";
  if (fp && !descending) body = "return (!isnan(a) && isnan(b)) || a < b;";
  if (!fp) body = descending ? "return a > b;" : "return a < b;";
  return std::string(fp && sizeof(T) == 8 ? "#pragma OPENCL EXTENSION cl_khr_fp64 : enable\n" : "") +
         "inline bool gc2cl_sort_less(" + t + " a, " + t + " b) { " + body + " }\n";
}

template <class T>
void sort_impl(cl_command_queue raw_queue, const DeviceRange& keys_at, const DeviceRange& index_at,
               std::int64_t inner, std::int64_t len, std::int64_t outer, bool descending) {
  bc::command_queue q(raw_queue);
  const bc::context context = q.get_context();
  const std::size_t n = static_cast<std::size_t>(inner * len * outer);
  bc::buffer keys(keys_at.buffer);
  bc::buffer index(index_at.buffer);
  const std::size_t k0 = keys_at.offset / sizeof(T);
  auto first = bc::make_buffer_iterator<T>(keys, k0);
  bc::vector<T> original(n, context), sorted(n, context);
  bc::copy(first, first + static_cast<std::ptrdiff_t>(n), original.begin(), q);
  bc::copy(original.begin(), original.end(), sorted.begin(), q);
  bc::vector<cl_int> perm(n, context), line(n, context);
  bc::iota(perm.begin(), perm.end(), 0, q);
  // 1: every element by value, its position carried along (stable: ties keep index order).
  bc::function<bool(T, T)> less =
      bc::make_function_from_source<bool(T, T)>("gc2cl_sort_less", less_source<T>(descending));
  bc::stable_sort_by_key(sorted.begin(), sorted.end(), perm.begin(), less, q);
  // 2: by line, stable, so that each line keeps its sorted order. The shape is a kernel argument
  // (a closure), so that a new shape builds nothing.
  const cl_int line_elems = static_cast<cl_int>(len * inner), line_inner = static_cast<cl_int>(inner);
  BOOST_COMPUTE_CLOSURE(int, to_line, (int p), (line_elems, line_inner),
                        { return (p / line_elems) * line_inner + p % line_inner; });
  bc::transform(perm.begin(), perm.end(), line.begin(), to_line, q);
  bc::stable_sort_by_key(line.begin(), line.end(), perm.begin(), q);
  // 3: keys and 1-based indices back in the array's layout; the program built once per context
  // and key type (Boost.Compute's program cache).
  const std::string options = "-cl-std=CL1.2 -DGC2CL_FP64 -DT=" + std::string(bc::type_name<T>());
  bc::program program = bc::program_cache::get_global_cache(context)->get_or_build(
      "gc2cl_sort_scatter", options, k_scatter_source, context);
  bc::kernel scatter(program, "gc2cl_sort_scatter");
  const cl_ulong k0_arg = k0, i0_arg = index_at.offset / sizeof(double);
  const cl_long inner_arg = inner, len_arg = len, n_arg = static_cast<cl_long>(n);
  scatter.set_args(original.get_buffer(), perm.get_buffer(), keys, k0_arg, index, i0_arg, inner_arg, len_arg,
                   n_arg);
  q.enqueue_1d_range_kernel(scatter, 0, n, 0);
}

bool sort_any(Elem e, cl_command_queue q, const DeviceRange& k, const DeviceRange& i, std::int64_t inner,
              std::int64_t len, std::int64_t outer, bool descending) {
  switch (e) {
    case Elem::F64: sort_impl<double>(q, k, i, inner, len, outer, descending); return true;
    case Elem::F32: sort_impl<float>(q, k, i, inner, len, outer, descending); return true;
    case Elem::I8: sort_impl<cl_char>(q, k, i, inner, len, outer, descending); return true;
    case Elem::U8: sort_impl<cl_uchar>(q, k, i, inner, len, outer, descending); return true;
    case Elem::I16: sort_impl<cl_short>(q, k, i, inner, len, outer, descending); return true;
    case Elem::U16: sort_impl<cl_ushort>(q, k, i, inner, len, outer, descending); return true;
    case Elem::I32: sort_impl<cl_int>(q, k, i, inner, len, outer, descending); return true;
    case Elem::U32: sort_impl<cl_uint>(q, k, i, inner, len, outer, descending); return true;
    case Elem::I64: sort_impl<cl_long>(q, k, i, inner, len, outer, descending); return true;
    case Elem::U64: sort_impl<cl_ulong>(q, k, i, inner, len, outer, descending); return true;
  }
  return false;
}
#endif

// The host round trip: read the keys, std::stable_sort each line in MATLAB's order, write keys and
// indices back. Measured faster than Boost.Compute's sort on PoCL's CPU device (docs/performance.md),
// where device memory is host memory anyway.
template <class T>
bool host_sort(LibraryCall& call, const DeviceRange& keys_at, const DeviceRange& index_at, std::int64_t inner,
               std::int64_t len, std::int64_t outer, bool descending) {
  const std::size_t n = static_cast<std::size_t>(inner * len * outer);
  std::vector<T> keys(n);
  std::vector<double> index(n);
  if (!call.read(keys_at, keys.data(), n * sizeof(T))) return false;
  sort_detail::sort_lines_on_host(keys.data(), index.data(), inner, len, outer, descending);
  return call.write(keys_at, keys.data(), n * sizeof(T)) && call.write(index_at, index.data(), n * sizeof(double));
}

bool host_sort_any(Elem e, LibraryCall& call, const DeviceRange& k, const DeviceRange& i, std::int64_t inner,
                   std::int64_t len, std::int64_t outer, bool descending) {
  switch (e) {
    case Elem::F64: return host_sort<double>(call, k, i, inner, len, outer, descending);
    case Elem::F32: return host_sort<float>(call, k, i, inner, len, outer, descending);
    case Elem::I8: return host_sort<std::int8_t>(call, k, i, inner, len, outer, descending);
    case Elem::U8: return host_sort<std::uint8_t>(call, k, i, inner, len, outer, descending);
    case Elem::I16: return host_sort<std::int16_t>(call, k, i, inner, len, outer, descending);
    case Elem::U16: return host_sort<std::uint16_t>(call, k, i, inner, len, outer, descending);
    case Elem::I32: return host_sort<std::int32_t>(call, k, i, inner, len, outer, descending);
    case Elem::U32: return host_sort<std::uint32_t>(call, k, i, inner, len, outer, descending);
    case Elem::I64: return host_sort<std::int64_t>(call, k, i, inner, len, outer, descending);
    case Elem::U64: return host_sort<std::uint64_t>(call, k, i, inner, len, outer, descending);
  }
  return false;
}

// Boost.Compute on devices other than CPUs, the host round trip on a CPU device (measured);
// GC2CL_SORT=boost or =host forces one.
bool sort_on_host(cl_command_queue queue) {
  if (const char* v = std::getenv("GC2CL_SORT")) {
    if (std::strcmp(v, "host") == 0) return true;
    if (std::strcmp(v, "boost") == 0) return false;
  }
  cl_device_id device = nullptr;
  cl_device_type type = 0;
  if (clGetCommandQueueInfo(queue, CL_QUEUE_DEVICE, sizeof device, &device, nullptr) != CL_SUCCESS ||
      clGetDeviceInfo(device, CL_DEVICE_TYPE, sizeof type, &type, nullptr) != CL_SUCCESS)
    return true;
  return (type & CL_DEVICE_TYPE_CPU) != 0;
}

}  // namespace

void sort_lines_with_index(void* keys, Elem elem, double* index, std::int64_t inner, std::int64_t len,
                           std::int64_t outer, bool descending) {
  if (inner <= 0 || len <= 0 || outer <= 0) return;
  auto failed = [](const std::string& detail) {
    set_library_error(detail);
    fail(cudaErrorLaunchFailure, "thrustSortImplWithIndex: " + detail);
  };
  const std::int64_t n = inner * len * outer;
  if (n > 0x7fffffff) return failed("more than 2^31 - 1 elements");
  LibraryCall call;
  if (!call.ok()) return failed(library_error_detail());
  DeviceRange k, i;
  if (!call.resolve(keys, static_cast<std::size_t>(n) * elem_bytes(elem), "thrustSortImplWithIndex: the keys", &k) ||
      !call.resolve(index, static_cast<std::size_t>(n) * sizeof(double), "thrustSortImplWithIndex: the index", &i))
    return failed(library_error_detail());
  if (k.offset % elem_bytes(elem) != 0 || i.offset % sizeof(double) != 0)
    return failed("an array is not aligned to its element size");
  if (sort_on_host(*call.queue())) {
    if (!host_sort_any(elem, call, k, i, inner, len, outer, descending)) failed(library_error_detail());
    return;
  }
#ifdef GC2CL_HAVE_BOOST_COMPUTE
  try {
    sort_any(elem, *call.queue(), k, i, inner, len, outer, descending);
  } catch (const std::exception& e) {
    failed(std::string("Boost.Compute: ") + e.what());
  }
#else
  (void)descending;
  failed("gc2cl was built without Boost.Compute (Debian's libboost-dev), which its sorts run on");
#endif
}

}  // namespace thrust_utils
}  // namespace gc2cl
