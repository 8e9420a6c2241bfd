// opencl_helper.h: the CUDA runtime subset that translated GPU Coder host code calls, implemented
// over OpenCL by gc2cl_runtime, plus gc2cl::launch, which replaces each `kernel<<<grid, block>>>(...)`.
// No OpenCL header is included here: translated code and the MathWorks emulation headers stay pure C++.
#ifndef GC2CL_OPENCL_HELPER_H
#define GC2CL_OPENCL_HELPER_H

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

#include "gc2cl_cuda_std_headers.h"  // what nvcc brings into every .cu, which generated code relies on

// ---------------------------------------------------------------------------------------------
// CUDA types
// ---------------------------------------------------------------------------------------------

// Launch dimensions. Converts from one unsigned integer, so `<<<8160U, 256U>>>` maps unchanged.
struct dim3 {
  unsigned int x, y, z;
  constexpr dim3(unsigned int vx = 1U, unsigned int vy = 1U, unsigned int vz = 1U)
      : x(vx), y(vy), z(vz) {}
};

// The real CUDA runtime values, so codes printed by translated code read the same as on CUDA.
enum cudaError {
  cudaSuccess = 0,
  cudaErrorInvalidValue = 1,
  cudaErrorMemoryAllocation = 2,
  cudaErrorInitializationError = 3,
  cudaErrorInvalidConfiguration = 9,
  cudaErrorInvalidSymbol = 13,
  cudaErrorInvalidDevicePointer = 17,
  cudaErrorInvalidMemcpyDirection = 21,
  cudaErrorInvalidDeviceFunction = 98,
  cudaErrorNoDevice = 100,
  cudaErrorInvalidDevice = 101,
  cudaErrorInvalidKernelImage = 200,
  cudaErrorNoKernelImageForDevice = 209,
  cudaErrorInvalidSource = 300,
  cudaErrorFileNotFound = 301,
  cudaErrorInvalidResourceHandle = 400,
  cudaErrorNotReady = 600,
  cudaErrorIllegalAddress = 700,
  cudaErrorLaunchOutOfResources = 701,
  cudaErrorMisalignedAddress = 716,
  cudaErrorLaunchFailure = 719,
  cudaErrorNotSupported = 801,
  cudaErrorUnknown = 999
};
typedef enum cudaError cudaError_t;

enum cudaMemcpyKind {
  cudaMemcpyHostToHost = 0,
  cudaMemcpyHostToDevice = 1,
  cudaMemcpyDeviceToHost = 2,
  cudaMemcpyDeviceToDevice = 3,
  cudaMemcpyDefault = 4  // direction inferred from the pointer table
};

// ---------------------------------------------------------------------------------------------
// CUDA runtime API (each returns a code and records failures for cudaGetLastError, as CUDA does)
// ---------------------------------------------------------------------------------------------

// Allocates `size` bytes; `*devPtr` receives an opaque device address (never dereferenceable on the
// host). size 0 gives a valid unique address that cannot be copied to. Fails with
// cudaErrorMemoryAllocation, cudaErrorInvalidValue (null devPtr) or an initialisation error.
cudaError_t cudaMalloc(void** devPtr, size_t size);
// `cudaMalloc(&gpu_x, 8000000ULL)` with `real_T (*gpu_x)[1000000]`, as GPU Coder writes it.
template <typename T>
inline cudaError_t cudaMalloc(T** devPtr, size_t size) {
  return ::cudaMalloc(reinterpret_cast<void**>(static_cast<void*>(devPtr)), size);
}
// Frees an allocation (the start address only). nullptr is a no-op; an unknown or already-freed
// address returns cudaErrorInvalidDevicePointer. Waits for queued work that may still use it.
cudaError_t cudaFree(void* devPtr);
// All kinds; device addresses may lie anywhere inside an allocation (offsets). Copies that reach
// past the end of an allocation return cudaErrorInvalidValue and copy nothing. Host-to-device
// returns once `src` may be reused; device-to-host returns once `dst` holds the data.
cudaError_t cudaMemcpy(void* dst, const void* src, size_t count, enum cudaMemcpyKind kind);
// Sets `count` bytes at a device address to the low byte of `value`.
cudaError_t cudaMemset(void* devPtr, int value, size_t count);
// Unified memory: host memory the host code uses directly, mirrored on the device for launches
// (uploaded before a launch that takes it, brought back by cudaDeviceSynchronize; see
// src/managed_memory.h). cudaFree and cudaMemcpy accept it.
enum : unsigned int { cudaMemAttachGlobal = 0x01U, cudaMemAttachHost = 0x02U };
cudaError_t cudaMallocManaged(void** devPtr, size_t size, unsigned int flags = cudaMemAttachGlobal);
template <typename T>
inline cudaError_t cudaMallocManaged(T** devPtr, size_t size, unsigned int flags = cudaMemAttachGlobal) {
  return ::cudaMallocManaged(reinterpret_cast<void**>(static_cast<void*>(devPtr)), size, flags);
}
// Symbols: a CUDA `__constant__`/`__device__` global becomes, after translation, a named device
// buffer the kernels take as a parameter (see helper_runtime/README.md, "Symbols"). The symbol is
// named by a string; it is created on first use with offset + count bytes (or with the size given
// to gc2cl::symbol_address). Offsets and sizes past the symbol's size return cudaErrorInvalidValue.
cudaError_t cudaMemcpyToSymbol(const char* symbol, const void* src, size_t count,
                               size_t offset = 0, enum cudaMemcpyKind kind = cudaMemcpyHostToDevice);
cudaError_t cudaMemcpyFromSymbol(void* dst, const char* symbol, size_t count, size_t offset = 0,
                                 enum cudaMemcpyKind kind = cudaMemcpyDeviceToHost);
// Streams and events. Every stream is the runtime's one in-order queue, so stream order always
// holds (stronger than CUDA's, never weaker). An event is recorded once the work queued before
// it has finished (cudaEventRecord waits for the queue), so cudaEventElapsedTime measures the
// wall time between two such points, in milliseconds.
struct CUstream_st;
typedef CUstream_st* cudaStream_t;
struct CUevent_st;
typedef CUevent_st* cudaEvent_t;
enum : unsigned int { cudaStreamDefault = 0x00U, cudaStreamNonBlocking = 0x01U };
enum : unsigned int {
  cudaEventDefault = 0x00U,
  cudaEventBlockingSync = 0x01U,
  cudaEventDisableTiming = 0x02U,
  cudaEventInterprocess = 0x04U
};
cudaError_t cudaStreamCreate(cudaStream_t* stream);
cudaError_t cudaStreamCreateWithFlags(cudaStream_t* stream, unsigned int flags);
cudaError_t cudaStreamDestroy(cudaStream_t stream);
cudaError_t cudaStreamSynchronize(cudaStream_t stream);
cudaError_t cudaStreamQuery(cudaStream_t stream);  // cudaSuccess once the queue is idle
cudaError_t cudaStreamWaitEvent(cudaStream_t stream, cudaEvent_t event, unsigned int flags = 0U);
cudaError_t cudaEventCreate(cudaEvent_t* event);
cudaError_t cudaEventCreateWithFlags(cudaEvent_t* event, unsigned int flags);
cudaError_t cudaEventDestroy(cudaEvent_t event);
cudaError_t cudaEventRecord(cudaEvent_t event, cudaStream_t stream = nullptr);
cudaError_t cudaEventSynchronize(cudaEvent_t event);
cudaError_t cudaEventQuery(cudaEvent_t event);  // cudaErrorNotReady until recorded
cudaError_t cudaEventElapsedTime(float* ms, cudaEvent_t start, cudaEvent_t end);
// The asynchronous copies complete before they return (allowed: CUDA only promises they are
// ordered in their stream).
cudaError_t cudaMemcpyAsync(void* dst, const void* src, size_t count, enum cudaMemcpyKind kind,
                            cudaStream_t stream = nullptr);
cudaError_t cudaMemsetAsync(void* devPtr, int value, size_t count, cudaStream_t stream = nullptr);

// Returns the last error and resets it to cudaSuccess / returns it without resetting.
cudaError_t cudaGetLastError(void);
cudaError_t cudaPeekAtLastError(void);
// Waits for every queued launch and copy (through the GC2CL_WAIT strategy).
cudaError_t cudaDeviceSynchronize(void);
// Frees everything, releases OpenCL objects; the next call re-reads the environment.
cudaError_t cudaDeviceReset(void);
cudaError_t cudaGetDeviceCount(int* count);  // OpenCL devices of the selected platform
cudaError_t cudaSetDevice(int device);       // before first use only; else cudaErrorNotSupported
cudaError_t cudaGetDevice(int* device);
const char* cudaGetErrorString(cudaError_t error);  // human text ("invalid argument", ...)
const char* cudaGetErrorName(cudaError_t error);    // the enum name ("cudaErrorInvalidValue")

// ---------------------------------------------------------------------------------------------
// gc2cl: the launch call the translator emits, and runtime queries
// ---------------------------------------------------------------------------------------------
namespace gc2cl {

// Where a translated TU's kernels come from. Both strings must have static storage duration
// (translated code uses literals): the runtime caches programs by these pointers.
// embedded_source == nullptr: load `cl_file` (search order in docs/contracts.md).
struct ProgramRef {
  const char* cl_file;
  const char* embedded_source;
};

// One kernel argument, built by global_arg / scalar_arg / packed_arg.
struct KernelArg {
  enum class Kind : unsigned char { global, scalar, packed };
  static constexpr size_t k_inline_bytes = 16;  // scalars up to this size are stored by value
  Kind kind;
  size_t size;
  const void* pointer;  // global: the device address; packed, or scalar > 16 bytes: the bytes
  alignas(8) unsigned char bytes[k_inline_bytes];  // scalar <= 16 bytes
  const void* data() const { return (kind == Kind::scalar && size <= k_inline_bytes) ? bytes : pointer; }
};

// A device address from cudaMalloc (or inside an allocation: resolved to cl_mem + offset).
// nullptr passes a null buffer.
inline KernelArg global_arg(const void* device_address) {
  KernelArg a{KernelArg::Kind::global, sizeof(void*), device_address, {}};
  return a;
}
// sizeof(T) bytes by value (T must match the OpenCL C parameter type's size).
template <typename T>
inline KernelArg scalar_arg(const T& value) {
  KernelArg a{KernelArg::Kind::scalar, sizeof(T), &value, {}};
  if (sizeof(T) <= KernelArg::k_inline_bytes) std::memcpy(a.bytes, &value, sizeof(T));
  return a;
}
// A struct of packed scalars: copied into a device buffer (one cached buffer per kernel and argument
// position, rewritten before each launch) passed as `__global const NAME_args *gc2cl_args`.
inline KernelArg packed_arg(const void* host_struct, size_t bytes) {
  KernelArg a{KernelArg::Kind::packed, bytes, host_struct, {}};
  return a;
}

// Enqueues `kernel` from `program` over NDRange global = grid*block per dimension, local = block.
// Returns nothing; failures are recorded for cudaGetLastError (detail: last_error_detail()).
// Does not wait for the kernel: completion is observed at blocking copies / cudaDeviceSynchronize.
void launch(const ProgramRef& program, const char* kernel, dim3 grid, dim3 block,
            std::initializer_list<KernelArg> args);

// Text of the most recent failure: the OpenCL error name, what failed, and for a program build
// failure the build log. Empty when nothing failed since start / cudaDeviceReset.
const char* last_error_detail();

// Forces the lazy initialisation now (platform, device, sub-devices, context, queues).
cudaError_t initialize();
// Releases everything (same as cudaDeviceReset); the environment is read again on next use.
void shutdown();

enum class WaitStrategy { block, poll };
// What the runtime chose (initialises it if needed).
struct RuntimeInfo {
  std::string platform_name;
  std::string device_name;
  unsigned clusters = 1;  // sub-devices a launch is spread over (GC2CL_CLUSTERS)
  WaitStrategy wait = WaitStrategy::block;
  bool profiling = false;
  // The device's memory is the host's (CL_DEVICE_HOST_UNIFIED_MEMORY, GC2CL_HOST_MAPPED not 0): a
  // copy while nothing is queued is a memcpy through a mapping of the buffer, not a command.
  bool host_mapped = false;
  // PoCL's CPU workers run pinned, worker i on CPU i (POCL_AFFINITY=1, set by the runtime unless
  // GC2CL_PIN_WORKERS=0, the user set POCL_AFFINITY, or the process may use other CPUs than exactly
  // 0..N-1 for PoCL's N workers).
  bool workers_pinned = false;
  std::string pinning;  // why, in a few words
  std::string build_options;
};
cudaError_t runtime_info(RuntimeInfo* info);

// What the runtime does before its first OpenCL call, for a program that makes OpenCL calls of its
// own before or beside it: sets POCL_AFFINITY=1 where the runtime would pin PoCL's workers.
// Returns whether they will be pinned; `reason` (optional) says why. Decided once per process.
bool prepare_pocl_workers(std::string* reason = nullptr);

// The NDRange the newest gc2cl::launch was enqueued with, as the runtime chose it: over
// sub-devices, a kernel that observes nothing but its global index may run narrower work-groups
// than its CUDA block (helper_runtime/README.md, "Narrower work-groups over sub-devices").
// All sizes 1 before the first launch.
struct LaunchGeometry {
  unsigned work_dim = 1;
  size_t global[3] = {1, 1, 1};
  size_t local[3] = {1, 1, 1};
};
LaunchGeometry last_launch_geometry();

// Builds (if needed) and writes the program's device binary to `path` (the NAME.pocl/NAME.clbin
// that GC2CL_PROGRAM_BINARY=1 loads). GC2CL_SAVE_BINARY=1 does this automatically after each
// source build, beside the .cl file (or in GC2CL_KERNEL_DIR).
cudaError_t save_program_binary(const ProgramRef& program, const char* path);

// How the program behind `program` was obtained, once it has been used: "source PATH",
// "embedded source" or "binary PATH"; "" before its first launch.
std::string program_origin(const ProgramRef& program);

// Device address of a named symbol buffer (see cudaMemcpyToSymbol), created zero-filled with
// `bytes` on first use; pass it to kernels with global_arg. nullptr on failure.
void* symbol_address(const char* symbol, size_t bytes);

// GPU Coder's R2019b emxArrays live in device memory as a whole struct ({T *data; int *size; ...}
// copied there with cudaMemcpy); kernels get its data and size pointers as two buffers. These
// read the pointer at `field` (0 = data, 1 = size) from the struct at `device_struct`, in stream
// order; nullptr (and a recorded error) when that read fails.
void* resident_emx_field(const void* device_struct, int field);
inline void* resident_emx_data(const void* device_struct) { return resident_emx_field(device_struct, 0); }
inline void* resident_emx_size(const void* device_struct) { return resident_emx_field(device_struct, 1); }

// True if `p` lies inside a live allocation.
bool is_device_pointer(const void* p);

// Adds a folder to the .cl search order's third place ("the directory given at build time by the
// out-dir's CMake project"). A translation unit compiled with -DGC2CL_KERNEL_BUILD_DIR="..." (or
// -DGC2CL_KERNEL_DIR="...", as gc2cl_translate() sets) registers that folder automatically
// through this header (see the end of the file).
void add_kernel_search_dir(const char* dir);

// Profiling (GC2CL_PROFILE=1): every kernel and transfer is timed through OpenCL events.
enum class ProfileKind { kernel, transfer };
struct ProfileEntry {
  std::string name;  // kernel name, or "HtoD", "DtoH", "DtoD", "memset"
  ProfileKind kind = ProfileKind::kernel;
  uint64_t count = 0;
  double total_ms = 0.0;
  double median_ms = 0.0;
  uint64_t bytes = 0;  // transfers: bytes moved in total
};
struct ProfileSnapshot {
  bool enabled = false;
  uint64_t kernel_count = 0;
  uint64_t transfer_count = 0;
  double kernel_ms = 0.0;    // sum of device execution time of all kernels
  double transfer_ms = 0.0;  // sum of device time of all transfers
  std::vector<ProfileEntry> entries;  // kernels first, then transfers, each sorted by name
};
// Waits for queued work, then returns the totals since start or the last profile_reset().
ProfileSnapshot profile_snapshot();
void profile_reset();
// Prints the summary table to stderr (also done at exit when GC2CL_PROFILE=1).
void print_profile_summary();

// GC2CL_KERNEL_DIR is what cmake/gc2clTranslate.cmake defines for translated sources.
// Internal linkage, one per translation unit: TUs of two out-dirs linked into one program (two
// translated exports) each register their own folder. (An inline variable would be merged into
// one, keeping a single folder.)
#if defined(GC2CL_KERNEL_BUILD_DIR) || defined(GC2CL_KERNEL_DIR)
namespace detail {
namespace {
#ifdef GC2CL_KERNEL_BUILD_DIR
[[maybe_unused]] const bool k_build_kernel_dir_registered =
    (add_kernel_search_dir(GC2CL_KERNEL_BUILD_DIR), true);
#else
[[maybe_unused]] const bool k_build_kernel_dir_registered =
    (add_kernel_search_dir(GC2CL_KERNEL_DIR), true);
#endif
}  // namespace
}  // namespace detail
#endif

}  // namespace gc2cl

#endif  // GC2CL_OPENCL_HELPER_H
