// The translated variant: the export's entry point as gc2cl translated it (frenet_planner.h of the
// translated folder), run on the gc2cl helper runtime. Compiled into the frenet_translated library
// (with FRENET_TRANSLATED_OPENCL) and, for the export's CPU emulation, into frenet_export_emulated.
#include <memory>
#include <string>

#include "entry_point_planner.h"
#include "frenet_planner.h"
#include "frenet_planner_terminate.h"

#if FRENET_TRANSLATED_OPENCL
#define CL_TARGET_OPENCL_VERSION 120
#include <CL/cl.h>

#include "opencl_helper.h"
#endif

namespace frenet {
namespace {

#if FRENET_TRANSLATED_OPENCL
// The translated code records runtime failures for cudaGetLastError(), as CUDA does.
bool last_error_clear(std::string& error)
{
  const cudaError_t code = cudaGetLastError();
  if (code == cudaSuccess) return true;
  error = std::string("translated entry point: ") + cudaGetErrorName(code) + ": " +
          cudaGetErrorString(code);
  return false;
}
#endif

}  // namespace

std::unique_ptr<Planner> make_translated_planner(std::string& error)
{
#if FRENET_TRANSLATED_OPENCL
  cl_uint platforms = 0;
  if (clGetPlatformIDs(0, nullptr, &platforms) != CL_SUCCESS || platforms == 0) {
    error = "no OpenCL platform";
    return nullptr;
  }
  return make_entry_point_planner(&frenet_planner, &frenet_planner_terminate, &last_error_clear);
#else
  (void)error;
  return make_entry_point_planner(&frenet_planner, &frenet_planner_terminate);
#endif
}

}  // namespace frenet
