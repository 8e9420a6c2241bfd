// Every OpenCL platform and device of this machine with what gc2cl cares about (versions, the
// extensions that decide which target profiles fit), and `--device SELECTOR`: the first device
// whose platform or device name holds SELECTOR, case-insensitively.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace gc2cl {

struct ClDevice {
  int index = 0;                 // within its platform (GC2CL_DEVICE of the helper runtime)
  void* id = nullptr;            // cl_device_id
  std::string name, vendor, version, driver_version, opencl_c_version, profile, type;
  std::string extensions;        // space-separated, as the device reports them
  std::uint64_t max_parameter_size = 0, max_work_group_size = 0, global_memory = 0;
  unsigned compute_units = 0;
  bool has_extension(const std::string& name) const;
};

struct ClPlatform {
  int index = 0;                 // in clGetPlatformIDs order (GC2CL_PLATFORM of the helper runtime)
  void* id = nullptr;            // cl_platform_id
  std::string name, vendor, version, profile;
  std::vector<ClDevice> devices;
};

struct ClInventory {
  bool loaded = false;           // libOpenCL opened
  std::string why;               // why there is no platform ("" when there is one)
  std::vector<ClPlatform> platforms;
};

// Starts the ICDs (PoCL loads LLVM): only when a device is needed.
ClInventory list_cl_devices();

struct ClChoice {
  const ClPlatform* platform = nullptr;
  const ClDevice* device = nullptr;
};
// `selector` "" = the first device of the first platform that has one (what gc2cl always used).
ClChoice choose_cl_device(const ClInventory& inventory, const std::string& selector);

// The helper runtime's switches that pick the device `selector` names in a translated program:
// {"GC2CL_PLATFORM=P", "GC2CL_DEVICE=D"} (docs/contracts.md); {} when none matches.
std::vector<std::string> helper_runtime_device_env(const std::string& selector);

// "platform 0 'Portable Computing Language': device 0 'pthread-...'", one per line, indented;
// "  (none: WHY)" when there is no device.
std::string describe_cl_devices(const ClInventory& inventory);

}  // namespace gc2cl
