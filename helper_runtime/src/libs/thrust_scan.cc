// gc2cl::thrust_utils::scan_lines (gc2cl_thrust.h): GPU Coder's Thrust scans on OpenCL. One
// work-item per line sums it in index order (the measured default, docs/performance.md); with
// GC2CL_SCAN=boost a single line goes through boost::compute::inclusive_scan.
#include "gc2cl_thrust.h"

#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <utility>

#include "error_state.h"
#include "gc2cl_library_detail.h"
#include "library_bridge.h"

#if __has_include(<boost/compute/algorithm/inclusive_scan.hpp>)
#define GC2CL_HAVE_BOOST_COMPUTE 1
#include <boost/compute/algorithm/inclusive_scan.hpp>
#include <boost/compute/algorithm/reverse.hpp>
#include <boost/compute/command_queue.hpp>
#include <boost/compute/iterator/buffer_iterator.hpp>
#endif

namespace gc2cl {
namespace thrust_utils {
namespace {

// The OpenCL C spelling of an element type.
const char* cl_type(Elem e) {
  switch (e) {
    case Elem::F64: return "double";
    case Elem::F32: return "float";
    case Elem::I8: return "char";
    case Elem::U8: return "uchar";
    case Elem::I16: return "short";
    case Elem::U16: return "ushort";
    case Elem::I32: return "int";
    case Elem::U32: return "uint";
    case Elem::I64: return "long";
    case Elem::U64: return "ulong";
  }
  return "int";
}

const char* k_scan_source = R"CL(
#ifdef GC2CL_FP64
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#endif
#pragma OPENCL FP_CONTRACT OFF
__kernel void gc2cl_scan_lines(__global T *data, ulong first, long inner, long len, long outer,
                               int reverse)
{
  const long line = (long)get_global_id(0);
  if (line >= inner * outer) return;
  __global T *base = data + first + (line / inner) * len * inner + line % inner;
  T acc = (T)0;
  for (long k = 0; k < len; k++) {
    const long at = (reverse ? len - 1 - k : k) * inner;
    acc += base[at];
    base[at] = acc;
  }
}
)CL";

// Built programs by (context, element type); contexts are never reused (ContextWatch).
struct Programs {
  ContextWatch watch;
  std::map<Elem, cl_program> built;
};

cl_kernel scan_kernel(cl_context context, Elem elem, std::string* error) {
  static Programs programs;
  if (programs.watch.changed(context)) programs.built.clear();  // the old context's are gone
  auto it = programs.built.find(elem);
  if (it == programs.built.end()) {
    cl_int err = CL_SUCCESS;
    const char* src = k_scan_source;
    cl_program p = clCreateProgramWithSource(context, 1, &src, nullptr, &err);
    if (err != CL_SUCCESS) {
      *error = "clCreateProgramWithSource failed (" + std::to_string(err) + ")";
      return nullptr;
    }
    std::string options = std::string("-cl-std=CL1.2 -DT=") + cl_type(elem);
    if (elem == Elem::F64) options += " -DGC2CL_FP64";
    err = clBuildProgram(p, 0, nullptr, options.c_str(), nullptr, nullptr);
    if (err != CL_SUCCESS) {
      clReleaseProgram(p);
      *error = std::string("the scan kernel does not build for ") + cl_type(elem) + " (" +
               std::to_string(err) + ")";
      return nullptr;
    }
    it = programs.built.emplace(elem, p).first;
  }
  cl_int err = CL_SUCCESS;
  cl_kernel k = clCreateKernel(it->second, "gc2cl_scan_lines", &err);
  if (err != CL_SUCCESS) *error = "clCreateKernel failed (" + std::to_string(err) + ")";
  return err == CL_SUCCESS ? k : nullptr;
}

bool use_boost() {
  const char* v = std::getenv("GC2CL_SCAN");
  return v != nullptr && std::strcmp(v, "boost") == 0;
}

#ifdef GC2CL_HAVE_BOOST_COMPUTE
template <class T>
void boost_scan(cl_command_queue queue, const DeviceRange& r, std::size_t n, bool reverse) {
  namespace bc = boost::compute;
  bc::command_queue q(queue);
  bc::buffer b(r.buffer);
  const std::size_t first = r.offset / sizeof(T);
  auto begin = bc::make_buffer_iterator<T>(b, first);
  auto end = bc::make_buffer_iterator<T>(b, first + n);
  if (reverse) bc::reverse(begin, end, q);
  bc::inclusive_scan(begin, end, begin, q);
  if (reverse) bc::reverse(begin, end, q);
}

bool boost_scan_any(Elem e, cl_command_queue queue, const DeviceRange& r, std::size_t n, bool reverse) {
  switch (e) {
    case Elem::F64: boost_scan<double>(queue, r, n, reverse); return true;
    case Elem::F32: boost_scan<float>(queue, r, n, reverse); return true;
    case Elem::I32: boost_scan<cl_int>(queue, r, n, reverse); return true;
    case Elem::U32: boost_scan<cl_uint>(queue, r, n, reverse); return true;
    case Elem::I64: boost_scan<cl_long>(queue, r, n, reverse); return true;
    case Elem::U64: boost_scan<cl_ulong>(queue, r, n, reverse); return true;
    default: return false;  // narrow integers: the line kernel
  }
}
#endif

}  // namespace

void scan_lines(void* data, Elem elem, std::int64_t inner, std::int64_t len, std::int64_t outer,
                bool reverse) {
  if (inner <= 0 || len <= 0 || outer <= 0) return;
  LibraryCall call;
  auto failed = [](const std::string& detail) {
    set_library_error(detail);
    fail(cudaErrorLaunchFailure, "mwCallThrustScan: " + detail);
  };
  if (!call.ok()) return failed(library_error_detail());
  const std::size_t elems = static_cast<std::size_t>(inner * len * outer);
  DeviceRange r;
  if (!call.resolve(data, elems * elem_bytes(elem), "mwCallThrustScan: the array", &r))
    return failed(library_error_detail());
  if (r.offset % elem_bytes(elem) != 0) return failed("the array is not aligned to its element size");
#ifdef GC2CL_HAVE_BOOST_COMPUTE
  if (use_boost() && inner * outer == 1) {
    try {
      if (boost_scan_any(elem, *call.queue(), r, elems, reverse)) return;
    } catch (const std::exception& e) {
      return failed(std::string("boost::compute::inclusive_scan: ") + e.what());
    }
  }
#endif
  std::string error;
  cl_kernel k = scan_kernel(call.context(), elem, &error);
  if (k == nullptr) return failed(error);
  const cl_ulong first = r.offset / elem_bytes(elem);
  const cl_long in = inner, ln = len, out = outer;
  const cl_int rev = reverse ? 1 : 0;
  cl_int err = clSetKernelArg(k, 0, sizeof(cl_mem), &r.buffer);
  err |= clSetKernelArg(k, 1, sizeof first, &first);
  err |= clSetKernelArg(k, 2, sizeof in, &in);
  err |= clSetKernelArg(k, 3, sizeof ln, &ln);
  err |= clSetKernelArg(k, 4, sizeof out, &out);
  err |= clSetKernelArg(k, 5, sizeof rev, &rev);
  const std::size_t lines = static_cast<std::size_t>(inner * outer);
  const std::size_t group = lines < 64 ? lines : 64;
  const std::size_t global = (lines + group - 1) / group * group;
  if (err == CL_SUCCESS)
    err = clEnqueueNDRangeKernel(*call.queue(), k, 1, nullptr, &global, &group, 0, nullptr, nullptr);
  clReleaseKernel(k);
  if (err != CL_SUCCESS) failed("the scan kernel did not launch (" + std::to_string(err) + ")");
}

}  // namespace thrust_utils
}  // namespace gc2cl
