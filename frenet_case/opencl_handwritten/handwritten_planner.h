// The hand-written OpenCL port of the FOT planner (raw OpenCL C API + frenet_candidates.cl): the
// bar gc2cl's translation of the export has to reach.
#pragma once

#include <memory>
#include <string>

#include "frenet_driver.h"

namespace frenet {

// Environment switches, the same names the gc2cl runtime reads (docs/contracts.md):
//   GC2CL_PLATFORM  platform index or name substring (default: the first with a device)
//   GC2CL_DEVICE    device index within the platform (default 0)
//   GC2CL_CLUSTERS  N: split the device into N sub-devices (clCreateSubDevices, equally) and give
//                   each a contiguous share of the candidates (default 1: the whole device)
//   GC2CL_PROFILE   1: profiling queues, kernel time per cycle (handwritten_last_kernel_ms)
//   GC2CL_WAIT      block (default): blocking read; poll: flush, then busy-poll the event status
//   FRENET_CL_LOCAL_SIZE  work-group size (default 0: the runtime chooses)
//   FRENET_CL_FP_CONTRACT off|on  (default off: #pragma OPENCL FP_CONTRACT OFF)
//   FRENET_CL_BUILD_OPTIONS  extra clBuildProgram options (for experiments)
//   FRENET_CL_SOURCE  a .cl file to build instead of the embedded frenet_candidates.cl
// Returns nullptr and sets `error` when no OpenCL device or fp64 is available or the program does
// not build.
std::unique_ptr<Planner> make_handwritten_planner(std::string& error);

// With GC2CL_PROFILE=1 the queues are created with profiling: the device time of the last plan()'s
// kernel in ms (first start to last end over the sub-devices); -1 when profiling is off.
double handwritten_last_kernel_ms();

}  // namespace frenet
