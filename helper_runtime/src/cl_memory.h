// ClStream: CUDA's default stream over OpenCL queues. Implements the MemoryBackend (buffers and
// transfers), enqueues kernels (one queue, or one chunk per sub-device queue chained by events so
// the order stays that of a single stream), applies the wait strategy at every synchronisation
// point, stages small host-to-device copies so cudaMemcpy returns without draining the queue, keeps
// the sub-buffers that kernel arguments at an offset need, and feeds profiling from events. On a
// device whose memory is the host's (CL_DEVICE_HOST_UNIFIED_MEMORY: PoCL's CPU device), a read or
// memset of a buffer that no unfinished command uses, and such a write while other commands are
// queued, is a memcpy through a mapping made once per buffer: no command, no wake-up.
#ifndef GC2CL_RUNTIME_CL_MEMORY_H
#define GC2CL_RUNTIME_CL_MEMORY_H

#include <CL/cl.h>

#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "launch_geometry.h"
#include "memory_backend.h"
#include "opencl_helper.h"
#include "profile_stats.h"

namespace gc2cl {

class ClStream : public MemoryBackend {
 public:
  // Copies up to this size are staged (copied into runtime memory, enqueued without waiting).
  static constexpr size_t k_stage_limit = 256 * 1024;

  // flush_launches: clFlush after each single-queue launch so the device starts at once (CUDA
  // semantics). PoCL starts commands on enqueue, so the runtime passes false there: the flush
  // measurably cost ~1.5 us per cycle in bench/ and bought nothing.
  // address_bits: the device's size_t width (32 or 64), which bounds the global offsets that carry
  // a split launch's geometry (launch_geometry.h).
  // host_mapped: the device's memory is the host's; copies to idle buffers become memcpy (above).
  ClStream(cl_context context, std::vector<cl_command_queue> queues, WaitStrategy wait, bool profiling,
           size_t base_address_align, bool flush_launches, unsigned address_bits = 64,
           bool host_mapped = false);
  ~ClStream() override;
  ClStream(const ClStream&) = delete;
  ClStream& operator=(const ClStream&) = delete;

  cudaError_t create_buffer(size_t bytes, BufferHandle* out) override;
  void release_buffer(BufferHandle buffer) override;
  cudaError_t write(BufferHandle dst, size_t offset, const void* src, size_t bytes) override;
  cudaError_t read(BufferHandle src, size_t offset, void* dst, size_t bytes) override;
  cudaError_t copy(BufferHandle src, size_t src_offset, BufferHandle dst, size_t dst_offset,
                   size_t bytes) override;
  cudaError_t fill(BufferHandle dst, size_t offset, unsigned char value, size_t bytes) override;

  // A buffer a kernel owns (packed arguments, staged sub-arrays): never host-mapped, since its
  // owner releases it with clReleaseMemObject, without the stream.
  cudaError_t create_kernel_buffer(size_t bytes, cl_mem* out);
  // The packed-argument upload: a staged write recorded as transfer "HtoD(args)".
  cudaError_t write_args(cl_mem dst, const void* src, size_t bytes);
  // Enqueues `kernel` (arguments already set) over `range`, split over all queues when there are
  // several. `name` must outlive the next synchronize(). `uses`: the buffers its arguments reach.
  cudaError_t enqueue_kernel(cl_kernel kernel, const NdRange& range, const char* name,
                             const std::vector<cl_mem>& uses);
  // A buffer for a kernel argument at `offset` inside `parent` (of `parent_size` bytes): a cached
  // sub-buffer. cudaErrorMisalignedAddress when offset is not a multiple of the device's base
  // address alignment.
  cudaError_t sub_buffer(cl_mem parent, size_t parent_size, size_t offset, cl_mem* out);
  size_t base_address_align() const { return m_align; }

  // Waits for everything enqueued so far.
  cudaError_t synchronize();
  // The same, without an OpenCL call where the stream knows its queue is already drained.
  cudaError_t finish_queued(const char* what) override;
  // Commands were enqueued on the stream's queue by someone else (a library call).
  void external_commands() { m_external = ++m_seq; }
  // Profiling: completed command times so far (synchronises first).
  ProfileStats& profile() { return m_profile; }
  bool profiling() const { return m_profiling; }

 private:
  struct Timed {
    std::vector<cl_event> events;  // several for a kernel spread over sub-devices
    ProfileKind kind;
    const char* name;
    uint64_t bytes;
  };
  // Arena for staged host data: blocks are never moved while a copy may read them; all of it is
  // recycled once the queue is known to be drained.
  struct StagingBlock {
    std::unique_ptr<unsigned char[]> data;
    size_t size = 0;
    size_t used = 0;
  };

  // Wait list and output event for the next command: in multi-queue mode every command waits for
  // the previous one; with profiling every command gets an event.
  bool needs_event() const { return m_multi || m_profiling; }
  const cl_event* wait_list() const { return m_deps.empty() ? nullptr : m_deps.data(); }
  cl_uint wait_count() const { return static_cast<cl_uint>(m_deps.size()); }
  // After enqueueing a command with output events `events` (retained by the caller once).
  void command_done(std::vector<cl_event>&& events, ProfileKind kind, const char* name, uint64_t bytes);
  cudaError_t drain(const char* what);  // waits for everything enqueued; `what` names it in errors
  void queue_drained();  // everything enqueued is complete: recycle staging, collect profiling
  void collect_profile();
  unsigned char* stage(const void* src, size_t bytes);
  cudaError_t enqueue_write(cl_mem dst, size_t offset, const void* src, size_t bytes, const char* name,
                            bool may_map);
  // The host address of `buffer` when a copy may be a memcpy now (host-mapped memory, no unfinished
  // command uses the buffer); mapped on first use while the queue is idle. nullptr: take the queue.
  unsigned char* idle_mapping(cl_mem buffer);
  // Command bookkeeping for idle_mapping: each enqueue is numbered and marks the buffers it uses.
  void command(std::initializer_list<cl_mem> uses) {
    ++m_seq;
    for (cl_mem m : uses) m_last_use[m] = m_seq;
  }
  bool queue_idle() const { return m_done == m_seq; }
  void host_copy_done(const char* name, uint64_t bytes, double ms);  // profiling of a memcpy
  cl_context m_context;
  std::vector<cl_command_queue> m_queues;
  cl_command_queue m_q0;
  WaitStrategy m_wait;
  bool m_profiling;
  bool m_multi;
  size_t m_align;
  bool m_flush_launches;
  std::vector<cl_event> m_deps;
  std::vector<Timed> m_timed;
  ProfileStats m_profile;
  std::vector<StagingBlock> m_staging;
  size_t m_staged_bytes = 0;
  // parent -> (offset, sub-buffer)
  std::unordered_map<cl_mem, std::vector<std::pair<size_t, cl_mem>>> m_sub_buffers;
  std::vector<Chunk> m_chunks;
  unsigned m_address_bits;
  bool m_host_mapped;
  uint64_t m_seq = 0;       // commands enqueued so far
  uint64_t m_done = 0;      // commands known to be complete (the queue was drained after them)
  uint64_t m_external = 0;  // the last command someone else enqueued (it may use any buffer)
  std::unordered_map<cl_mem, uint64_t> m_last_use;  // host-mapped devices only
  std::unordered_map<cl_mem, unsigned char*> m_mapped;  // buffer -> its host mapping
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_CL_MEMORY_H
