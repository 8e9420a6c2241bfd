#include "cl_context.h"

#include <cctype>
#include <cstdlib>

#include "cl_errors.h"
#include "error_state.h"
#include "worker_pinning.h"

namespace gc2cl {
namespace {

std::string platform_info(cl_platform_id p, cl_platform_info what) {
  size_t n = 0;
  if (clGetPlatformInfo(p, what, 0, nullptr, &n) != CL_SUCCESS || n == 0) return "";
  std::string s(n, '\0');
  clGetPlatformInfo(p, what, n, &s[0], nullptr);
  s.resize(n - 1);
  return s;
}

std::string device_name(cl_device_id d) {
  size_t n = 0;
  if (clGetDeviceInfo(d, CL_DEVICE_NAME, 0, nullptr, &n) != CL_SUCCESS || n == 0) return "";
  std::string s(n, '\0');
  clGetDeviceInfo(d, CL_DEVICE_NAME, n, &s[0], nullptr);
  s.resize(n - 1);
  return s;
}

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

cudaError_t cl_fail(const std::string& what, cl_int err) { return fail(cuda_error_from_cl(err), cl_failure(what, err)); }

std::vector<cl_device_id> platform_devices(cl_platform_id p) {
  cl_uint n = 0;
  if (clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, 0, nullptr, &n) != CL_SUCCESS || n == 0) return {};
  std::vector<cl_device_id> d(n);
  clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, n, d.data(), nullptr);
  return d;
}

cudaError_t select_platform(const RuntimeConfig& config, cl_platform_id* out) {
  apply_worker_pinning(config.pin_workers);  // PoCL starts its workers in the first OpenCL call
  cl_uint n = 0;
  cl_int err = clGetPlatformIDs(0, nullptr, &n);
  if (err != CL_SUCCESS || n == 0) {
    return fail(cudaErrorNoDevice, err != CL_SUCCESS ? cl_failure("no OpenCL platform: clGetPlatformIDs", err)
                                                     : std::string("no OpenCL platform is installed"));
  }
  std::vector<cl_platform_id> platforms(n);
  clGetPlatformIDs(n, platforms.data(), nullptr);
  std::string names;
  for (cl_uint i = 0; i < n; ++i) names += (i ? ", " : "") + std::to_string(i) + ": " + platform_info(platforms[i], CL_PLATFORM_NAME);
  if (config.platform.empty()) {
    for (cl_platform_id p : platforms) {
      if (!platform_devices(p).empty()) {
        *out = p;
        return cudaSuccess;
      }
    }
    return fail(cudaErrorNoDevice, "no OpenCL platform has a device (platforms: " + names + ")");
  }
  if (all_digits(config.platform)) {
    const unsigned long index = std::strtoul(config.platform.c_str(), nullptr, 10);
    if (index >= n) {
      return fail(cudaErrorInvalidDevice, "GC2CL_PLATFORM=" + config.platform + ": only " + std::to_string(n) +
                                              " platform(s) (" + names + ")");
    }
    *out = platforms[index];
    return cudaSuccess;
  }
  for (cl_platform_id p : platforms) {
    if (platform_info(p, CL_PLATFORM_NAME).find(config.platform) != std::string::npos ||
        platform_info(p, CL_PLATFORM_VENDOR).find(config.platform) != std::string::npos) {
      *out = p;
      return cudaSuccess;
    }
  }
  return fail(cudaErrorInvalidDevice,
              "GC2CL_PLATFORM='" + config.platform + "' matches no platform (" + names + ")");
}

}  // namespace

cudaError_t count_cl_devices(const RuntimeConfig& config, int* count) {
  cl_platform_id p = nullptr;
  const cudaError_t e = select_platform(config, &p);
  if (e != cudaSuccess) return e;
  *count = static_cast<int>(platform_devices(p).size());
  return cudaSuccess;
}

cudaError_t create_cl_setup(const RuntimeConfig& config, ClSetup* out) {
  ClSetup s;
  cudaError_t e = select_platform(config, &s.platform);
  if (e != cudaSuccess) return e;
  s.platform_name = platform_info(s.platform, CL_PLATFORM_NAME);
  s.platform_version = platform_info(s.platform, CL_PLATFORM_VERSION);
  const std::vector<cl_device_id> devices = platform_devices(s.platform);
  if (config.device < 0 || static_cast<size_t>(config.device) >= devices.size()) {
    return fail(cudaErrorInvalidDevice, "GC2CL_DEVICE=" + std::to_string(config.device) + ": platform '" +
                                            s.platform_name + "' has " + std::to_string(devices.size()) +
                                            " device(s)");
  }
  s.root_device = devices[config.device];
  s.device_name = device_name(s.root_device);
  cl_uint align_bits = 1024;
  clGetDeviceInfo(s.root_device, CL_DEVICE_MEM_BASE_ADDR_ALIGN, sizeof align_bits, &align_bits, nullptr);
  s.base_address_align = align_bits / 8 ? align_bits / 8 : 1;
  cl_uint address_bits = 64;
  clGetDeviceInfo(s.root_device, CL_DEVICE_ADDRESS_BITS, sizeof address_bits, &address_bits, nullptr);
  s.address_bits = address_bits == 32 ? 32U : 64U;
  cl_bool unified = CL_FALSE;
  clGetDeviceInfo(s.root_device, CL_DEVICE_HOST_UNIFIED_MEMORY, sizeof unified, &unified, nullptr);
  s.host_unified_memory = unified == CL_TRUE;
  cl_int err = CL_SUCCESS;

  if (config.clusters > 1) {
    cl_uint units = 0;
    clGetDeviceInfo(s.root_device, CL_DEVICE_MAX_COMPUTE_UNITS, sizeof units, &units, nullptr);
    if (units < config.clusters) {
      return fail(cudaErrorNotSupported, "GC2CL_CLUSTERS=" + std::to_string(config.clusters) + ": device '" +
                                             s.device_name + "' has only " + std::to_string(units) +
                                             " compute unit(s)");
    }
    const cl_device_partition_property props[] = {CL_DEVICE_PARTITION_EQUALLY,
                                                  static_cast<cl_device_partition_property>(units / config.clusters), 0};
    cl_uint made = 0;
    err = clCreateSubDevices(s.root_device, props, 0, nullptr, &made);
    if (err != CL_SUCCESS) return cl_fail("clCreateSubDevices(CL_DEVICE_PARTITION_EQUALLY)", err);
    std::vector<cl_device_id> subs(made);
    err = clCreateSubDevices(s.root_device, props, made, subs.data(), nullptr);
    if (err != CL_SUCCESS) return cl_fail("clCreateSubDevices(CL_DEVICE_PARTITION_EQUALLY)", err);
    // units / clusters per sub-device can yield more sub-devices than asked (e.g. 5 units, 2
    // clusters -> 2+2+1): keep the first N, release the rest.
    for (size_t i = config.clusters; i < subs.size(); ++i) clReleaseDevice(subs[i]);
    subs.resize(config.clusters);
    s.devices = subs;
    s.sub_devices = true;
    s.device_name += " x" + std::to_string(config.clusters) + " sub-devices";
  } else {
    s.devices = {s.root_device};
  }

  const cl_context_properties cprops[] = {CL_CONTEXT_PLATFORM, reinterpret_cast<cl_context_properties>(s.platform), 0};
  s.context = clCreateContext(cprops, static_cast<cl_uint>(s.devices.size()), s.devices.data(), nullptr, nullptr, &err);
  if (!s.context) {
    release_cl_setup(&s);
    return cl_fail("clCreateContext", err);
  }
  s.profiling = config.profile;
  for (cl_device_id d : s.devices) {
    // clCreateCommandQueue is deprecated in 2.0 but is the 1.2 API this runtime targets.
    cl_command_queue q = clCreateCommandQueue(s.context, d, s.profiling ? CL_QUEUE_PROFILING_ENABLE : 0, &err);
    if (!q) {
      release_cl_setup(&s);
      return cl_fail("clCreateCommandQueue", err);
    }
    s.queues.push_back(q);
  }
  *out = s;
  return cudaSuccess;
}

void release_cl_setup(ClSetup* s) {
  for (cl_command_queue q : s->queues) clReleaseCommandQueue(q);
  s->queues.clear();
  if (s->context) clReleaseContext(s->context);
  s->context = nullptr;
  if (s->sub_devices)
    for (cl_device_id d : s->devices) clReleaseDevice(d);
  s->devices.clear();
  s->sub_devices = false;
}

}  // namespace gc2cl
