// CUDA streams and events over the runtime's one in-order queue (see opencl_helper.h): a stream
// is a handle that synchronises the queue, an event a completion time point.
#include <chrono>

#include "error_state.h"
#include "opencl_helper.h"

struct CUstream_st {
  unsigned int flags = 0U;
};

struct CUevent_st {
  unsigned int flags = 0U;
  bool recorded = false;
  std::chrono::steady_clock::time_point at;
};

cudaError_t cudaStreamCreate(cudaStream_t* stream) { return cudaStreamCreateWithFlags(stream, 0U); }

cudaError_t cudaStreamCreateWithFlags(cudaStream_t* stream, unsigned int flags) {
  if (stream == nullptr) return gc2cl::fail(cudaErrorInvalidValue, "cudaStreamCreate: null stream pointer");
  *stream = new CUstream_st{flags};
  return cudaSuccess;
}

cudaError_t cudaStreamDestroy(cudaStream_t stream) {
  if (stream == nullptr) return gc2cl::fail(cudaErrorInvalidResourceHandle, "cudaStreamDestroy: null stream");
  delete stream;
  return cudaSuccess;
}

// The default stream (nullptr) and every created one are the same queue.
cudaError_t cudaStreamSynchronize(cudaStream_t) { return cudaDeviceSynchronize(); }
cudaError_t cudaStreamQuery(cudaStream_t) { return cudaDeviceSynchronize(); }
cudaError_t cudaStreamWaitEvent(cudaStream_t, cudaEvent_t event, unsigned int) {
  return event == nullptr ? gc2cl::fail(cudaErrorInvalidResourceHandle, "cudaStreamWaitEvent: null event")
                          : cudaSuccess;  // in-order: the event's work precedes what follows
}

cudaError_t cudaEventCreate(cudaEvent_t* event) { return cudaEventCreateWithFlags(event, 0U); }

cudaError_t cudaEventCreateWithFlags(cudaEvent_t* event, unsigned int flags) {
  if (event == nullptr) return gc2cl::fail(cudaErrorInvalidValue, "cudaEventCreate: null event pointer");
  *event = new CUevent_st{flags, false, {}};
  return cudaSuccess;
}

cudaError_t cudaEventDestroy(cudaEvent_t event) {
  if (event == nullptr) return gc2cl::fail(cudaErrorInvalidResourceHandle, "cudaEventDestroy: null event");
  delete event;
  return cudaSuccess;
}

cudaError_t cudaEventRecord(cudaEvent_t event, cudaStream_t) {
  if (event == nullptr) return gc2cl::fail(cudaErrorInvalidResourceHandle, "cudaEventRecord: null event");
  const cudaError_t e = cudaDeviceSynchronize();  // the point where the work before it is done
  event->at = std::chrono::steady_clock::now();
  event->recorded = e == cudaSuccess;
  return e;
}

cudaError_t cudaEventSynchronize(cudaEvent_t event) {
  if (event == nullptr) return gc2cl::fail(cudaErrorInvalidResourceHandle, "cudaEventSynchronize: null event");
  return cudaSuccess;  // recorded events are complete; an unrecorded one completes at once in CUDA too
}

cudaError_t cudaEventQuery(cudaEvent_t event) {
  if (event == nullptr) return gc2cl::fail(cudaErrorInvalidResourceHandle, "cudaEventQuery: null event");
  return cudaSuccess;
}

cudaError_t cudaEventElapsedTime(float* ms, cudaEvent_t start, cudaEvent_t end) {
  if (ms == nullptr) return gc2cl::fail(cudaErrorInvalidValue, "cudaEventElapsedTime: null result pointer");
  if (start == nullptr || end == nullptr)
    return gc2cl::fail(cudaErrorInvalidResourceHandle, "cudaEventElapsedTime: null event");
  if ((start->flags | end->flags) & cudaEventDisableTiming)
    return gc2cl::fail(cudaErrorInvalidResourceHandle, "cudaEventElapsedTime: an event was created with cudaEventDisableTiming");
  if (!start->recorded || !end->recorded)
    return gc2cl::fail(cudaErrorNotReady, "cudaEventElapsedTime: an event has not been recorded");
  *ms = std::chrono::duration<float, std::milli>(end->at - start->at).count();
  return cudaSuccess;
}

cudaError_t cudaMemcpyAsync(void* dst, const void* src, size_t count, enum cudaMemcpyKind kind,
                            cudaStream_t) {
  return cudaMemcpy(dst, src, count, kind);
}

cudaError_t cudaMemsetAsync(void* devPtr, int value, size_t count, cudaStream_t) {
  return cudaMemset(devPtr, value, count);
}
