// OpenCL platform/device selection by the environment switches, the optional split into N
// sub-devices (CL_DEVICE_PARTITION_EQUALLY, the stand-in for Kalray compute clusters), and the one
// context + one in-order queue per (sub-)device that all buffers and launches share.
#ifndef GC2CL_RUNTIME_CL_CONTEXT_H
#define GC2CL_RUNTIME_CL_CONTEXT_H

#include <CL/cl.h>

#include <string>
#include <vector>

#include "opencl_helper.h"
#include "runtime_config.h"

namespace gc2cl {

struct ClSetup {
  cl_platform_id platform = nullptr;
  cl_device_id root_device = nullptr;
  std::vector<cl_device_id> devices;  // the sub-devices, or just root_device
  bool sub_devices = false;           // devices were created by clCreateSubDevices
  cl_context context = nullptr;
  std::vector<cl_command_queue> queues;  // one per entry of devices
  std::string platform_name;
  std::string device_name;
  std::string platform_version;
  size_t base_address_align = 128;  // bytes; sub-buffer offsets must be multiples of it
  unsigned address_bits = 64;       // CL_DEVICE_ADDRESS_BITS: the device's size_t
  bool host_unified_memory = false; // CL_DEVICE_HOST_UNIFIED_MEMORY (PoCL's CPU device)
  bool profiling = false;
};

// Creates everything; on failure returns the code (recorded with its detail) and leaves *out
// released.
cudaError_t create_cl_setup(const RuntimeConfig& config, ClSetup* out);
void release_cl_setup(ClSetup* setup);
// Devices of the platform that GC2CL_PLATFORM selects (for cudaGetDeviceCount).
cudaError_t count_cl_devices(const RuntimeConfig& config, int* count);

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_CL_CONTEXT_H
