// OpenCL status codes: their names (CL_OUT_OF_RESOURCES, ...) and the cudaError_t each maps to.
// Pure functions over the numeric codes; no OpenCL platform needed.
#ifndef GC2CL_RUNTIME_CL_ERRORS_H
#define GC2CL_RUNTIME_CL_ERRORS_H

#include <string>

#include "opencl_helper.h"

namespace gc2cl {

const char* cl_error_name(int cl_status);  // "CL_UNKNOWN_ERROR" for codes it does not know
cudaError_t cuda_error_from_cl(int cl_status);
// "<what>: <CL_NAME> (<code>)", the detail text for fail().
std::string cl_failure(const std::string& what, int cl_status);

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_CL_ERRORS_H
