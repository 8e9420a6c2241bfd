#include "wait.h"

#include <string>

#include "cl_errors.h"
#include "error_state.h"

namespace gc2cl {
namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

cudaError_t status_error(const char* what, cl_int status) {
  return fail(status < 0 ? cudaErrorLaunchFailure : cuda_error_from_cl(status),
              cl_failure(std::string(what) + ": command ended with status", status));
}

cudaError_t poll_event(cl_event event, const char* what) {
  for (;;) {
    cl_int status = CL_QUEUED;
    const cl_int err =
        clGetEventInfo(event, CL_EVENT_COMMAND_EXECUTION_STATUS, sizeof status, &status, nullptr);
    if (err != CL_SUCCESS) return fail(cuda_error_from_cl(err), cl_failure(std::string(what) + ": clGetEventInfo", err));
    if (status == CL_COMPLETE) return cudaSuccess;
    if (status < 0) return status_error(what, status);
    cpu_relax();
  }
}

}  // namespace

cudaError_t wait_for_events(WaitStrategy strategy, cl_uint count, const cl_event* events, const char* what) {
  if (count == 0) return cudaSuccess;
  if (strategy == WaitStrategy::block) {
    const cl_int err = clWaitForEvents(count, events);
    if (err == CL_SUCCESS) return cudaSuccess;
    if (err != CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST)
      return fail(cuda_error_from_cl(err), cl_failure(std::string(what) + ": clWaitForEvents", err));
    for (cl_uint i = 0; i < count; ++i) {
      cl_int status = CL_COMPLETE;
      clGetEventInfo(events[i], CL_EVENT_COMMAND_EXECUTION_STATUS, sizeof status, &status, nullptr);
      if (status < 0) return status_error(what, status);
    }
    return fail(cudaErrorLaunchFailure, cl_failure(std::string(what) + ": clWaitForEvents", err));
  }
  for (cl_uint i = 0; i < count; ++i) {
    const cudaError_t e = poll_event(events[i], what);
    if (e != cudaSuccess) return e;
  }
  return cudaSuccess;
}

cudaError_t finish_queue(WaitStrategy strategy, cl_command_queue queue, const char* what) {
  if (strategy == WaitStrategy::block) {
    const cl_int err = clFinish(queue);
    return err == CL_SUCCESS ? cudaSuccess
                             : fail(cuda_error_from_cl(err), cl_failure(std::string(what) + ": clFinish", err));
  }
  cl_event marker = nullptr;
  cl_int err = clEnqueueMarkerWithWaitList(queue, 0, nullptr, &marker);
  if (err == CL_SUCCESS) err = clFlush(queue);
  if (err != CL_SUCCESS) {
    if (marker) clReleaseEvent(marker);
    return fail(cuda_error_from_cl(err), cl_failure(std::string(what) + ": clEnqueueMarkerWithWaitList", err));
  }
  const cudaError_t e = poll_event(marker, what);
  clReleaseEvent(marker);
  return e;
}

}  // namespace gc2cl
