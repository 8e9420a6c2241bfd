// Completion waits, the one place the GC2CL_WAIT strategy applies: `block` hands the wait to the
// OpenCL implementation (clWaitForEvents / clFinish, which may sleep: PoCL's CPU driver does),
// `poll` spins on CL_EVENT_COMMAND_EXECUTION_STATUS so wake-up latency is not tied to a timer tick.
#ifndef GC2CL_RUNTIME_WAIT_H
#define GC2CL_RUNTIME_WAIT_H

#include <CL/cl.h>

#include "opencl_helper.h"

namespace gc2cl {

// Waits until all `count` events are complete. A command that ended in error gives
// cudaErrorLaunchFailure (recorded, naming `what`).
cudaError_t wait_for_events(WaitStrategy strategy, cl_uint count, const cl_event* events, const char* what);
// Waits until everything enqueued on `queue` is complete.
cudaError_t finish_queue(WaitStrategy strategy, cl_command_queue queue, const char* what);

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_WAIT_H
