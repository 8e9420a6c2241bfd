// The CUDA runtime entry points and gc2cl queries of opencl_helper.h: lock, make sure the runtime
// is up, delegate. Errors are recorded for cudaGetLastError by the layers below.
#include <cstdio>
#include <cstdlib>

#include "cl_context.h"
#include "error_state.h"
#include "opencl_helper.h"
#include "profile_stats.h"
#include "runtime.h"
#include "worker_pinning.h"

using gc2cl::Runtime;

namespace {
using Lock = std::lock_guard<std::mutex>;
const char* process_env(const char* name) { return std::getenv(name); }
}  // namespace

cudaError_t cudaMalloc(void** devPtr, size_t size) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  if (devPtr) *devPtr = nullptr;
  const cudaError_t e = rt.ready();
  return e != cudaSuccess ? e : rt.memory().allocate(size, devPtr);
}

cudaError_t cudaMallocManaged(void** devPtr, size_t size, unsigned int) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  if (devPtr) *devPtr = nullptr;
  const cudaError_t e = rt.ready();
  return e != cudaSuccess ? e : rt.managed().allocate(rt.memory(), size, devPtr);
}

cudaError_t cudaFree(void* devPtr) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  if (!devPtr) return cudaSuccess;
  cudaError_t managed_result = cudaSuccess;
  if (rt.initialised() && rt.managed().release(rt.memory(), devPtr, &managed_result)) return managed_result;
  if (!rt.initialised()) {
    return gc2cl::fail(cudaErrorInvalidDevicePointer, "cudaFree: unknown device pointer (the runtime holds no allocations)");
  }
  return rt.memory().release(devPtr);
}

cudaError_t cudaMemcpy(void* dst, const void* src, size_t count, enum cudaMemcpyKind kind) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  cudaError_t e = rt.ready();
  if (e != cudaSuccess) return e;
  // Managed memory is host memory here: bring it up to date, then copy as host memory.
  const bool dst_managed = rt.managed().contains(dst), src_managed = rt.managed().contains(src);
  if (dst_managed || src_managed) {
    if (dst_managed && (e = rt.managed().to_host(rt.memory(), dst)) != cudaSuccess) return e;
    if (src_managed && (e = rt.managed().to_host(rt.memory(), src)) != cudaSuccess) return e;
    const bool dst_device = !dst_managed && rt.memory().table().find(reinterpret_cast<uintptr_t>(dst));
    const bool src_device = !src_managed && rt.memory().table().find(reinterpret_cast<uintptr_t>(src));
    kind = dst_device ? cudaMemcpyHostToDevice : src_device ? cudaMemcpyDeviceToHost : cudaMemcpyHostToHost;
  }
  return rt.memory().copy(dst, src, count, kind);
}

cudaError_t cudaMemset(void* devPtr, int value, size_t count) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  const cudaError_t e = rt.ready();
  return e != cudaSuccess ? e : rt.memory().set(devPtr, value, count);
}

cudaError_t cudaMemcpyToSymbol(const char* symbol, const void* src, size_t count, size_t offset,
                               enum cudaMemcpyKind kind) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  const cudaError_t e = rt.ready();
  return e != cudaSuccess ? e : rt.memory().copy_to_symbol(symbol, src, count, offset, kind);
}

cudaError_t cudaMemcpyFromSymbol(void* dst, const char* symbol, size_t count, size_t offset,
                                 enum cudaMemcpyKind kind) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  const cudaError_t e = rt.ready();
  return e != cudaSuccess ? e : rt.memory().copy_from_symbol(dst, symbol, count, offset, kind);
}

cudaError_t cudaGetLastError(void) { return gc2cl::take_last_error(); }
cudaError_t cudaPeekAtLastError(void) { return gc2cl::peek_last_error(); }

cudaError_t cudaDeviceSynchronize(void) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  cudaError_t e = rt.ready();
  if (e == cudaSuccess) e = rt.stream().synchronize();
  // What kernels wrote to managed memory is the host's to read now.
  return e != cudaSuccess ? e : rt.managed().after_synchronize(rt.memory());
}

cudaError_t cudaDeviceReset(void) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  rt.shutdown();
  return cudaSuccess;
}

cudaError_t cudaGetDeviceCount(int* count) {
  if (!count) return gc2cl::fail(cudaErrorInvalidValue, "cudaGetDeviceCount: count is null");
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  *count = 0;
  gc2cl::RuntimeConfig config;
  std::string error;
  if (!gc2cl::read_runtime_config(process_env, &config, &error))
    return gc2cl::fail(cudaErrorInitializationError, error);
  return gc2cl::count_cl_devices(config, count);
}

cudaError_t cudaSetDevice(int device) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  if (device < 0) return gc2cl::fail(cudaErrorInvalidDevice, "cudaSetDevice(" + std::to_string(device) + ")");
  if (rt.initialised()) {
    if (device == rt.config().device) return cudaSuccess;
    return gc2cl::fail(cudaErrorNotSupported, "cudaSetDevice(" + std::to_string(device) +
                                                  "): the runtime already uses device " +
                                                  std::to_string(rt.config().device) + " (call cudaDeviceReset first)");
  }
  rt.device_override = device;
  return cudaSuccess;
}

cudaError_t cudaGetDevice(int* device) {
  if (!device) return gc2cl::fail(cudaErrorInvalidValue, "cudaGetDevice: device is null");
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  const cudaError_t e = rt.ready();
  if (e != cudaSuccess) return e;
  *device = rt.config().device;
  return cudaSuccess;
}

namespace gc2cl {

cudaError_t initialize() {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  return rt.ready();
}

void shutdown() {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  rt.shutdown();
}

cudaError_t runtime_info(RuntimeInfo* info) {
  if (!info) return fail(cudaErrorInvalidValue, "runtime_info: info is null");
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  const cudaError_t e = rt.ready();
  if (e != cudaSuccess) return e;
  info->platform_name = rt.setup().platform_name;
  info->device_name = rt.setup().device_name;
  info->clusters = static_cast<unsigned>(rt.setup().devices.size());
  info->wait = rt.config().wait;
  info->profiling = rt.setup().profiling;
  info->host_mapped = rt.config().host_mapped && rt.setup().host_unified_memory;
  const WorkerPinning& pinning = apply_worker_pinning(rt.config().pin_workers);
  info->workers_pinned = pinning.pinned;
  info->pinning = pinning.reason;
  info->build_options = rt.programs().base_options();
  if (!rt.config().extra_build_options.empty()) info->build_options += " " + rt.config().extra_build_options;
  return cudaSuccess;
}

LaunchGeometry last_launch_geometry() {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  const NdRange& r = rt.last_launch();
  LaunchGeometry g;
  g.work_dim = r.work_dim;
  for (int d = 0; d < 3; ++d) {
    g.global[d] = r.global[d];
    g.local[d] = r.local[d];
  }
  return g;
}

bool prepare_pocl_workers(std::string* reason) {
  RuntimeConfig config;
  std::string error;
  const bool valid = read_runtime_config(process_env, &config, &error);
  // An invalid GC2CL_* value is the runtime's error to report at initialisation; pin nothing here.
  if (!valid) {
    if (reason) *reason = error;
    return false;
  }
  const WorkerPinning& pinning = apply_worker_pinning(config.pin_workers);
  if (reason) *reason = pinning.reason;
  return pinning.pinned;
}

cudaError_t save_program_binary(const ProgramRef& program, const char* path) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  const cudaError_t e = rt.ready();
  return e != cudaSuccess ? e : rt.programs().save_binary(program, path);
}

std::string program_origin(const ProgramRef& program) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  return rt.initialised() ? rt.programs().origin(program) : std::string();
}

void* symbol_address(const char* symbol, size_t bytes) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  if (rt.ready() != cudaSuccess) return nullptr;
  return rt.memory().symbol_address(symbol, bytes);
}

void* resident_emx_field(const void* device_struct, int field) {
  void* value = nullptr;
  // cudaMemcpy is ordered after every launch and copy before it, as the kernel's view would be.
  const cudaError_t e = cudaMemcpy(&value, static_cast<const char*>(device_struct) + field * sizeof(void*),
                                   sizeof value, cudaMemcpyDeviceToHost);
  return e == cudaSuccess ? value : nullptr;
}

bool is_device_pointer(const void* p) {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  return rt.initialised() && rt.memory().table().find(reinterpret_cast<uintptr_t>(p)) != nullptr;
}

ProfileSnapshot profile_snapshot() {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  ProfileSnapshot snap;
  if (!rt.initialised() || !rt.stream().profiling()) return snap;
  rt.stream().synchronize();
  snap = rt.stream().profile().snapshot();
  snap.enabled = true;
  return snap;
}

void profile_reset() {
  Runtime& rt = Runtime::instance();
  Lock lock(rt.mutex());
  if (!rt.initialised() || !rt.stream().profiling()) return;
  rt.stream().synchronize();
  rt.stream().profile().reset();
}

void print_profile_summary() {
  const ProfileSnapshot snap = profile_snapshot();
  if (!snap.enabled) {
    std::fputs("gc2cl profile: profiling is off (set GC2CL_PROFILE=1)\n", stderr);
    return;
  }
  std::fputs(format_profile(snap).c_str(), stderr);
}

}  // namespace gc2cl
