#include "cl_errors.h"

#include <CL/cl.h>

namespace gc2cl {
namespace {
struct ClError {
  int code;
  const char* name;
  cudaError_t cuda;
};
#define GC2CL_CL(code, cuda) {code, #code, cuda}
const ClError k_cl_errors[] = {
    GC2CL_CL(CL_SUCCESS, cudaSuccess),
    GC2CL_CL(CL_DEVICE_NOT_FOUND, cudaErrorNoDevice),
    GC2CL_CL(CL_DEVICE_NOT_AVAILABLE, cudaErrorNoDevice),
    GC2CL_CL(CL_COMPILER_NOT_AVAILABLE, cudaErrorInvalidSource),
    GC2CL_CL(CL_MEM_OBJECT_ALLOCATION_FAILURE, cudaErrorMemoryAllocation),
    GC2CL_CL(CL_OUT_OF_RESOURCES, cudaErrorLaunchOutOfResources),
    GC2CL_CL(CL_OUT_OF_HOST_MEMORY, cudaErrorMemoryAllocation),
    GC2CL_CL(CL_PROFILING_INFO_NOT_AVAILABLE, cudaErrorNotReady),
    GC2CL_CL(CL_MEM_COPY_OVERLAP, cudaErrorInvalidValue),
    GC2CL_CL(CL_IMAGE_FORMAT_MISMATCH, cudaErrorInvalidValue),
    GC2CL_CL(CL_IMAGE_FORMAT_NOT_SUPPORTED, cudaErrorNotSupported),
    GC2CL_CL(CL_BUILD_PROGRAM_FAILURE, cudaErrorInvalidSource),
    GC2CL_CL(CL_MAP_FAILURE, cudaErrorUnknown),
    GC2CL_CL(CL_MISALIGNED_SUB_BUFFER_OFFSET, cudaErrorMisalignedAddress),
    GC2CL_CL(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST, cudaErrorLaunchFailure),
    GC2CL_CL(CL_COMPILE_PROGRAM_FAILURE, cudaErrorInvalidSource),
    GC2CL_CL(CL_LINKER_NOT_AVAILABLE, cudaErrorInvalidSource),
    GC2CL_CL(CL_LINK_PROGRAM_FAILURE, cudaErrorInvalidSource),
    GC2CL_CL(CL_DEVICE_PARTITION_FAILED, cudaErrorNotSupported),
    GC2CL_CL(CL_KERNEL_ARG_INFO_NOT_AVAILABLE, cudaErrorNotSupported),
    GC2CL_CL(CL_INVALID_VALUE, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_DEVICE_TYPE, cudaErrorInvalidDevice),
    GC2CL_CL(CL_INVALID_PLATFORM, cudaErrorNoDevice),
    GC2CL_CL(CL_INVALID_DEVICE, cudaErrorInvalidDevice),
    GC2CL_CL(CL_INVALID_CONTEXT, cudaErrorInvalidResourceHandle),
    GC2CL_CL(CL_INVALID_QUEUE_PROPERTIES, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_COMMAND_QUEUE, cudaErrorInvalidResourceHandle),
    GC2CL_CL(CL_INVALID_HOST_PTR, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_MEM_OBJECT, cudaErrorInvalidDevicePointer),
    GC2CL_CL(CL_INVALID_IMAGE_FORMAT_DESCRIPTOR, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_IMAGE_SIZE, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_SAMPLER, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_BINARY, cudaErrorInvalidKernelImage),
    GC2CL_CL(CL_INVALID_BUILD_OPTIONS, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_PROGRAM, cudaErrorInvalidKernelImage),
    GC2CL_CL(CL_INVALID_PROGRAM_EXECUTABLE, cudaErrorInvalidKernelImage),
    GC2CL_CL(CL_INVALID_KERNEL_NAME, cudaErrorInvalidDeviceFunction),
    GC2CL_CL(CL_INVALID_KERNEL_DEFINITION, cudaErrorInvalidDeviceFunction),
    GC2CL_CL(CL_INVALID_KERNEL, cudaErrorInvalidDeviceFunction),
    GC2CL_CL(CL_INVALID_ARG_INDEX, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_ARG_VALUE, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_ARG_SIZE, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_KERNEL_ARGS, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_WORK_DIMENSION, cudaErrorInvalidConfiguration),
    GC2CL_CL(CL_INVALID_WORK_GROUP_SIZE, cudaErrorInvalidConfiguration),
    GC2CL_CL(CL_INVALID_WORK_ITEM_SIZE, cudaErrorInvalidConfiguration),
    GC2CL_CL(CL_INVALID_GLOBAL_OFFSET, cudaErrorInvalidConfiguration),
    GC2CL_CL(CL_INVALID_EVENT_WAIT_LIST, cudaErrorInvalidResourceHandle),
    GC2CL_CL(CL_INVALID_EVENT, cudaErrorInvalidResourceHandle),
    GC2CL_CL(CL_INVALID_OPERATION, cudaErrorNotSupported),
    GC2CL_CL(CL_INVALID_GL_OBJECT, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_BUFFER_SIZE, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_MIP_LEVEL, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_GLOBAL_WORK_SIZE, cudaErrorInvalidConfiguration),
    GC2CL_CL(CL_INVALID_PROPERTY, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_IMAGE_DESCRIPTOR, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_COMPILER_OPTIONS, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_LINKER_OPTIONS, cudaErrorInvalidValue),
    GC2CL_CL(CL_INVALID_DEVICE_PARTITION_COUNT, cudaErrorNotSupported),
    {-1001, "CL_PLATFORM_NOT_FOUND_KHR", cudaErrorNoDevice},
};
#undef GC2CL_CL
const ClError* find(int code) {
  for (const ClError& e : k_cl_errors)
    if (e.code == code) return &e;
  return nullptr;
}
}  // namespace

const char* cl_error_name(int cl_status) {
  const ClError* e = find(cl_status);
  return e ? e->name : "CL_UNKNOWN_ERROR";
}

cudaError_t cuda_error_from_cl(int cl_status) {
  const ClError* e = find(cl_status);
  return e ? e->cuda : cudaErrorUnknown;
}

std::string cl_failure(const std::string& what, int cl_status) {
  return what + ": " + cl_error_name(cl_status) + " (" + std::to_string(cl_status) + ")";
}

}  // namespace gc2cl
