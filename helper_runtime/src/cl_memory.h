// ClStream: CUDA's default stream over OpenCL queues. Implements the MemoryBackend (buffers and
// transfers), enqueues kernels (one queue, or one chunk per sub-device queue chained by events so
// the order stays that of a single stream), applies the wait strategy at every synchronisation
// point, stages small host-to-device copies so cudaMemcpy returns without draining the queue, keeps
// the sub-buffers that kernel arguments at an offset need, and feeds profiling from events.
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
  ClStream(cl_context context, std::vector<cl_command_queue> queues, WaitStrategy wait, bool profiling,
           size_t base_address_align, bool flush_launches, unsigned address_bits = 64);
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

  // The packed-argument upload: a staged write recorded as transfer "HtoD(args)".
  cudaError_t write_args(cl_mem dst, const void* src, size_t bytes);
  // Enqueues `kernel` (arguments already set) over `range`, split over all queues when there are
  // several. `name` must outlive the next synchronize().
  cudaError_t enqueue_kernel(cl_kernel kernel, const NdRange& range, const char* name);
  // A buffer for a kernel argument at `offset` inside `parent` (of `parent_size` bytes): a cached
  // sub-buffer. cudaErrorMisalignedAddress when offset is not a multiple of the device's base
  // address alignment.
  cudaError_t sub_buffer(cl_mem parent, size_t parent_size, size_t offset, cl_mem* out);
  size_t base_address_align() const { return m_align; }

  // Waits for everything enqueued so far.
  cudaError_t synchronize();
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
  void queue_drained();  // everything enqueued is complete: recycle staging, collect profiling
  void collect_profile();
  unsigned char* stage(const void* src, size_t bytes);
  cudaError_t enqueue_write(cl_mem dst, size_t offset, const void* src, size_t bytes, const char* name);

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
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_CL_MEMORY_H
