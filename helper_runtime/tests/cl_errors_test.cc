// OpenCL status names and their CUDA mapping (constants only: needs no OpenCL platform).
#include <catch2/catch.hpp>

#include <CL/cl.h>

#include "cl_errors.h"

TEST_CASE("OpenCL errors keep their names and map to CUDA codes", "[cl_errors]") {
  struct Case {
    int cl;
    const char* name;
    cudaError_t cuda;
  } cases[] = {
      {CL_SUCCESS, "CL_SUCCESS", cudaSuccess},
      {CL_OUT_OF_RESOURCES, "CL_OUT_OF_RESOURCES", cudaErrorLaunchOutOfResources},
      {CL_MEM_OBJECT_ALLOCATION_FAILURE, "CL_MEM_OBJECT_ALLOCATION_FAILURE", cudaErrorMemoryAllocation},
      {CL_BUILD_PROGRAM_FAILURE, "CL_BUILD_PROGRAM_FAILURE", cudaErrorInvalidSource},
      {CL_INVALID_KERNEL_NAME, "CL_INVALID_KERNEL_NAME", cudaErrorInvalidDeviceFunction},
      {CL_INVALID_WORK_GROUP_SIZE, "CL_INVALID_WORK_GROUP_SIZE", cudaErrorInvalidConfiguration},
      {CL_MISALIGNED_SUB_BUFFER_OFFSET, "CL_MISALIGNED_SUB_BUFFER_OFFSET", cudaErrorMisalignedAddress},
      {CL_INVALID_BINARY, "CL_INVALID_BINARY", cudaErrorInvalidKernelImage},
      {-1001, "CL_PLATFORM_NOT_FOUND_KHR", cudaErrorNoDevice},
      {-12345, "CL_UNKNOWN_ERROR", cudaErrorUnknown},
  };
  for (const Case& c : cases) {
    INFO("status " << c.cl);
    CHECK(std::string(gc2cl::cl_error_name(c.cl)) == c.name);
    CHECK(gc2cl::cuda_error_from_cl(c.cl) == c.cuda);
  }
  CHECK(gc2cl::cl_failure("clEnqueueNDRangeKernel(k)", CL_INVALID_WORK_GROUP_SIZE) ==
        "clEnqueueNDRangeKernel(k): CL_INVALID_WORK_GROUP_SIZE (-54)");
}

TEST_CASE("CUDA error names and texts", "[cl_errors]") {
  CHECK(std::string(cudaGetErrorName(cudaSuccess)) == "cudaSuccess");
  CHECK(std::string(cudaGetErrorString(cudaSuccess)) == "no error");
  CHECK(std::string(cudaGetErrorName(cudaErrorInvalidValue)) == "cudaErrorInvalidValue");
  CHECK(std::string(cudaGetErrorString(cudaErrorMemoryAllocation)) == "out of memory");
  CHECK(std::string(cudaGetErrorName(cudaErrorLaunchFailure)) == "cudaErrorLaunchFailure");
  CHECK(static_cast<int>(cudaErrorLaunchFailure) == 719);
  CHECK(static_cast<int>(cudaErrorInvalidDevicePointer) == 17);
  CHECK(static_cast<int>(cudaErrorMisalignedAddress) == 716);
  CHECK(std::string(cudaGetErrorString(static_cast<cudaError_t>(12345))) == "unrecognized error code");
}
