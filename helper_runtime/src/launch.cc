// gc2cl::launch: the call each `kernel<<<grid, block>>>(args)` becomes. The hot path is a pointer-
// keyed hash lookup of the cached kernel, clSetKernelArg per argument (device addresses resolved
// through the pointer table, sub-buffers for offsets, packed structs staged into a cached buffer)
// and one non-blocking enqueue: no synchronisation.
#include <cstdio>
#include <string>
#include <vector>

#include "cl_errors.h"
#include "error_state.h"
#include "launch_geometry.h"
#include "opencl_helper.h"
#include "runtime.h"

namespace gc2cl {
namespace {

std::string dims(dim3 d) {
  return "(" + std::to_string(d.x) + "," + std::to_string(d.y) + "," + std::to_string(d.z) + ")";
}

cudaError_t arg_fail(cudaError_t code, const KernelEntry& k, unsigned index, const std::string& what) {
  return fail(code, "kernel '" + k.name + "' argument " + std::to_string(index) + ": " + what);
}

// The argument-owned buffer at `index`, at least `bytes` large.
cudaError_t owned_buffer(Runtime& rt, KernelEntry& k, unsigned index, size_t bytes, cl_mem* out) {
  if (k.packed_size[index] < bytes) {
    if (k.packed[index]) clReleaseMemObject(k.packed[index]);
    k.packed[index] = nullptr;
    k.packed_size[index] = 0;
    cl_mem b = nullptr;
    const cudaError_t e = rt.stream().create_kernel_buffer(bytes, &b);
    if (e != cudaSuccess) return e;
    k.packed[index] = b;
    k.packed_size[index] = bytes;
  }
  *out = k.packed[index];
  return cudaSuccess;
}

// A sub-array argument whose offset no sub-buffer can start at (below the device's base address
// alignment, e.g. GPU Coder's `&(*gpu_x)[100 * k]` slices of doubles): the kernel gets a copy of the
// allocation's tail in an argument-owned buffer, copied back after the launch. Ordered like every
// other command of the stream, so the kernel sees and leaves exactly what it would in place.
struct StagedArg {
  cl_mem parent = nullptr;
  size_t offset = 0;
  size_t bytes = 0;
  cl_mem copy = nullptr;
};

// The position of another global argument than `index` inside the allocation at `base`, or -1.
int other_arg_in(Runtime& rt, std::initializer_list<KernelArg> args, unsigned index, uintptr_t base) {
  int j = 0;
  for (const KernelArg& a : args) {
    if (static_cast<unsigned>(j) != index && a.kind == KernelArg::Kind::global && a.pointer) {
      const Allocation* alloc = rt.memory().table().find(reinterpret_cast<uintptr_t>(a.pointer));
      if (alloc && alloc->base == base) return j;
    }
    ++j;
  }
  return -1;
}

cudaError_t set_args(Runtime& rt, KernelEntry& k, std::initializer_list<KernelArg> args,
                     std::vector<StagedArg>* staged, std::vector<cl_mem>* uses) {
  unsigned index = 0;
  for (const KernelArg& a : args) {
    cl_int err = CL_SUCCESS;
    switch (a.kind) {
      case KernelArg::Kind::global: {
        cl_mem m = nullptr;
        if (a.pointer) {
          uintptr_t address = reinterpret_cast<uintptr_t>(a.pointer);
          const Allocation* alloc = rt.memory().table().find(address);
          if (!alloc && rt.managed().contains(a.pointer)) {  // cudaMallocManaged memory
            const void* device = nullptr;
            const cudaError_t e = rt.managed().device_address_for_launch(rt.memory(), a.pointer, &device);
            if (e != cudaSuccess) return e;
            address = reinterpret_cast<uintptr_t>(device);
            alloc = rt.memory().table().find(address);
          }
          if (!alloc) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%p", a.pointer);
            return arg_fail(cudaErrorInvalidDevicePointer, k, index,
                            std::string(buf) + " is not inside a live device allocation");
          }
          const size_t offset = address - alloc->base;
          m = static_cast<cl_mem>(alloc->buffer);
          uses->push_back(m);
          if (offset != 0 && offset % rt.stream().base_address_align() != 0) {
            // A staged copy is only equivalent to the original when no other argument reaches the
            // same allocation (the kernel would see two diverging copies of it).
            const int other = other_arg_in(rt, args, index, alloc->base);
            if (other >= 0) {
              return arg_fail(cudaErrorMisalignedAddress, k, index,
                              "offset " + std::to_string(offset) + " into its allocation is not a multiple of the "
                              "device's " + std::to_string(rt.stream().base_address_align()) +
                              "-byte base address alignment, and argument " + std::to_string(other) +
                              " reaches the same allocation, so it cannot be passed as a copy either");
            }
            StagedArg st{m, offset, alloc->size - offset, nullptr};
            cudaError_t e = owned_buffer(rt, k, index, st.bytes, &st.copy);
            if (e == cudaSuccess) e = rt.stream().copy(st.parent, st.offset, st.copy, 0, st.bytes);
            if (e != cudaSuccess) return e;
            staged->push_back(st);
            m = st.copy;
          } else if (offset != 0) {
            const cudaError_t e = rt.stream().sub_buffer(m, alloc->size, offset, &m);
            if (e != cudaSuccess) {
              const std::string detail = last_error_detail();
              return arg_fail(e, k, index, detail.substr(detail.find(": ") + 2));
            }
          }
        }
        err = clSetKernelArg(k.kernel, index, sizeof(cl_mem), &m);
        break;
      }
      case KernelArg::Kind::scalar:
        err = clSetKernelArg(k.kernel, index, a.size, a.data());
        break;
      case KernelArg::Kind::packed: {
        if (!a.pointer || a.size == 0) return arg_fail(cudaErrorInvalidValue, k, index, "packed_arg without bytes");
        cl_mem buffer = nullptr;
        cudaError_t e = owned_buffer(rt, k, index, a.size, &buffer);
        if (e == cudaSuccess) e = rt.stream().write_args(buffer, a.pointer, a.size);
        if (e != cudaSuccess) return e;
        err = clSetKernelArg(k.kernel, index, sizeof(cl_mem), &k.packed[index]);
        break;
      }
    }
    if (err != CL_SUCCESS) {
      return arg_fail(cuda_error_from_cl(err), k, index,
                      cl_failure("clSetKernelArg(" + std::to_string(a.size) + " bytes)", err));
    }
    ++index;
  }
  return cudaSuccess;
}

// GC2CL_LAUNCH_LOG: the kernel's name, before it is enqueued (called under the runtime's lock).
void log_launch(const RuntimeConfig& config, const std::string& kernel) {
  static std::FILE* const log =
      config.launch_log.empty() ? nullptr : std::fopen(config.launch_log.c_str(), "a");
  static std::string last;
  if (log == nullptr || last == kernel) return;
  last = kernel;
  std::fprintf(log, "%s\n", kernel.c_str());
  std::fflush(log);
}

}  // namespace

void launch(const ProgramRef& program, const char* kernel, dim3 grid, dim3 block,
            std::initializer_list<KernelArg> args) {
  Runtime& rt = Runtime::instance();
  std::lock_guard<std::mutex> lock(rt.mutex());
  if (rt.ready() != cudaSuccess) return;
  KernelEntry* k = nullptr;
  if (rt.programs().kernel(program, kernel, &k) != cudaSuccess) return;
  NdRange range;
  if (make_ndrange(grid, block, &range) != cudaSuccess) {
    fail(cudaErrorInvalidConfiguration, "launch of kernel '" + k->name + "' with grid " + dims(grid) + " block " +
                                            dims(block) + ": every dimension must be at least 1");
    return;
  }
  if (args.size() != k->num_args) {
    fail(cudaErrorInvalidValue, "launch of kernel '" + k->name + "': " + std::to_string(args.size()) +
                                    " arguments given, the kernel takes " + std::to_string(k->num_args));
    return;
  }
  std::vector<StagedArg> staged;
  // The allocations the kernel reaches (not idle until it completes); reused from launch to launch
  // under the runtime's lock, so that a launch allocates nothing.
  static std::vector<cl_mem> uses;
  uses.clear();
  if (set_args(rt, *k, args, &staged, &uses) != cudaSuccess) return;
  const unsigned queues = static_cast<unsigned>(rt.setup().queues.size());
  if (k->may_narrow) narrow_for_clusters(&range, queues);
  rt.note_launch(range);
  log_launch(rt.config(), k->name);
  if (rt.stream().enqueue_kernel(k->kernel, range, k->name.c_str(), uses) != cudaSuccess) return;
  for (const StagedArg& st : staged) {
    if (rt.stream().copy(st.copy, 0, st.parent, st.offset, st.bytes) != cudaSuccess) return;
  }
}

}  // namespace gc2cl
