#include "pipeline/opencl_devices.h"

#include <algorithm>
#include <cctype>

#include "pipeline/opencl_library.h"

namespace gc2cl {
namespace {

template <typename Query, typename Object>
std::string text(Query query, Object object, cl_uint what) {
  std::size_t size = 0;
  if (query(object, what, 0, nullptr, &size) != CL_SUCCESS || size == 0) return "";
  std::string s(size, '\0');
  query(object, what, size, s.data(), nullptr);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

template <typename T>
T number(const OpenClLibrary& cl, cl_device_id d, cl_device_info what) {
  T v = 0;
  if (cl.device_info(d, what, sizeof v, &v, nullptr) != CL_SUCCESS) return 0;
  return v;
}

std::string type_name(cl_device_type t) {
  if (t & CL_DEVICE_TYPE_GPU) return "gpu";
  if (t & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
  if (t & CL_DEVICE_TYPE_CPU) return "cpu";
  return "other";
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

ClDevice read_device(const OpenClLibrary& cl, cl_device_id d, int index) {
  ClDevice out;
  out.index = index;
  out.id = d;
  out.name = text(cl.device_info, d, CL_DEVICE_NAME);
  out.vendor = text(cl.device_info, d, CL_DEVICE_VENDOR);
  out.version = text(cl.device_info, d, CL_DEVICE_VERSION);
  out.driver_version = text(cl.device_info, d, CL_DRIVER_VERSION);
  out.opencl_c_version = text(cl.device_info, d, CL_DEVICE_OPENCL_C_VERSION);
  out.profile = text(cl.device_info, d, CL_DEVICE_PROFILE);
  out.extensions = text(cl.device_info, d, CL_DEVICE_EXTENSIONS);
  out.type = type_name(number<cl_device_type>(cl, d, CL_DEVICE_TYPE));
  out.max_parameter_size = number<std::size_t>(cl, d, CL_DEVICE_MAX_PARAMETER_SIZE);
  out.max_work_group_size = number<std::size_t>(cl, d, CL_DEVICE_MAX_WORK_GROUP_SIZE);
  out.global_memory = number<cl_ulong>(cl, d, CL_DEVICE_GLOBAL_MEM_SIZE);
  out.compute_units = number<cl_uint>(cl, d, CL_DEVICE_MAX_COMPUTE_UNITS);
  return out;
}

}  // namespace

bool ClDevice::has_extension(const std::string& ext) const {
  std::size_t pos = 0;
  while ((pos = extensions.find(ext, pos)) != std::string::npos) {
    const std::size_t end = pos + ext.size();
    if ((pos == 0 || extensions[pos - 1] == ' ') && (end == extensions.size() || extensions[end] == ' '))
      return true;
    pos = end;
  }
  return false;
}

ClInventory list_cl_devices() {
  ClInventory inv;
  const OpenClLibrary* cl = opencl_library(&inv.why);
  if (cl == nullptr) return inv;
  inv.loaded = true;
  cl_uint count = 0;
  if (cl->get_platforms(0, nullptr, &count) != CL_SUCCESS || count == 0) {
    inv.why = "no OpenCL platform";
    return inv;
  }
  std::vector<cl_platform_id> ids(count);
  cl->get_platforms(count, ids.data(), nullptr);
  bool any_device = false;
  for (cl_uint i = 0; i < count; ++i) {
    ClPlatform p;
    p.index = static_cast<int>(i);
    p.id = ids[i];
    p.name = text(cl->platform_info, ids[i], CL_PLATFORM_NAME);
    p.vendor = text(cl->platform_info, ids[i], CL_PLATFORM_VENDOR);
    p.version = text(cl->platform_info, ids[i], CL_PLATFORM_VERSION);
    p.profile = text(cl->platform_info, ids[i], CL_PLATFORM_PROFILE);
    cl_uint n = 0;
    if (cl->get_devices(ids[i], CL_DEVICE_TYPE_ALL, 0, nullptr, &n) == CL_SUCCESS && n > 0) {
      std::vector<cl_device_id> devices(n);
      cl->get_devices(ids[i], CL_DEVICE_TYPE_ALL, n, devices.data(), nullptr);
      for (cl_uint k = 0; k < n; ++k) p.devices.push_back(read_device(*cl, devices[k], static_cast<int>(k)));
      any_device = true;
    }
    inv.platforms.push_back(std::move(p));
  }
  if (!any_device) inv.why = "no OpenCL device";
  return inv;
}

ClChoice choose_cl_device(const ClInventory& inventory, const std::string& selector) {
  const std::string want = lower(selector);
  for (const ClPlatform& p : inventory.platforms) {
    const bool platform_matches = lower(p.name).find(want) != std::string::npos;
    for (const ClDevice& d : p.devices) {
      if (want.empty() || platform_matches || lower(d.name).find(want) != std::string::npos)
        return {&p, &d};
    }
  }
  return {};
}

std::vector<std::string> helper_runtime_device_env(const std::string& selector) {
  const ClInventory inventory = list_cl_devices();
  const ClChoice choice = choose_cl_device(inventory, selector);
  if (choice.device == nullptr) return {};
  return {"GC2CL_PLATFORM=" + std::to_string(choice.platform->index),
          "GC2CL_DEVICE=" + std::to_string(choice.device->index)};
}

std::string describe_cl_devices(const ClInventory& inventory) {
  std::string out;
  for (const ClPlatform& p : inventory.platforms) {
    if (p.devices.empty()) {
      out += "  platform " + std::to_string(p.index) + " '" + p.name + "': no device\n";
    }
    for (const ClDevice& d : p.devices) {
      out += "  platform " + std::to_string(p.index) + " '" + p.name + "': device " +
             std::to_string(d.index) + " '" + d.name + "'\n";
    }
  }
  if (out.empty()) out = "  (none: " + (inventory.why.empty() ? std::string("no OpenCL device") : inventory.why) + ")\n";
  return out;
}

}  // namespace gc2cl
