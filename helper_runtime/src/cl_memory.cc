#include "cl_memory.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>

#include "cl_errors.h"
#include "error_state.h"
#include "wait.h"

namespace gc2cl {
namespace {
cudaError_t cl_fail(const std::string& what, cl_int err) { return fail(cuda_error_from_cl(err), cl_failure(what, err)); }
constexpr size_t k_staging_block = 1024 * 1024;
constexpr size_t k_staging_cap = 64 * 1024 * 1024;  // synchronise rather than stage more than this
}  // namespace

ClStream::ClStream(cl_context context, std::vector<cl_command_queue> queues, WaitStrategy wait,
                   bool profiling, size_t base_address_align, bool flush_launches, unsigned address_bits,
                   bool host_mapped)
    : m_context(context),
      m_queues(std::move(queues)),
      m_q0(m_queues.front()),
      m_wait(wait),
      m_profiling(profiling),
      m_multi(m_queues.size() > 1),
      m_align(base_address_align ? base_address_align : 1),
      m_flush_launches(flush_launches),
      m_chunks(m_queues.size()),
      m_address_bits(address_bits),
      m_host_mapped(host_mapped) {}

ClStream::~ClStream() {
  synchronize();
  for (auto& [buffer, host] : m_mapped) clEnqueueUnmapMemObject(m_q0, buffer, host, 0, nullptr, nullptr);
  if (!m_mapped.empty()) clFinish(m_q0);
  m_mapped.clear();
  for (auto& entry : m_sub_buffers)
    for (auto& sub : entry.second) clReleaseMemObject(sub.second);
  m_sub_buffers.clear();
}

void ClStream::command_done(std::vector<cl_event>&& events, ProfileKind kind, const char* name, uint64_t bytes) {
  if (m_multi) {
    for (cl_event e : m_deps) clReleaseEvent(e);
    m_deps = events;
    if (m_profiling)
      for (cl_event e : events) clRetainEvent(e);
  }
  if (m_profiling) {
    m_timed.push_back(Timed{std::move(events), kind, name, bytes});
  }
}

void ClStream::collect_profile() {
  for (Timed& t : m_timed) {
    cl_ulong start = ~cl_ulong(0), end = 0;
    bool ok = true;
    for (cl_event e : t.events) {
      cl_ulong s = 0, f = 0;
      ok = ok && clGetEventProfilingInfo(e, CL_PROFILING_COMMAND_START, sizeof s, &s, nullptr) == CL_SUCCESS &&
           clGetEventProfilingInfo(e, CL_PROFILING_COMMAND_END, sizeof f, &f, nullptr) == CL_SUCCESS;
      start = std::min(start, s);
      end = std::max(end, f);
      clReleaseEvent(e);
    }
    if (ok && end >= start) m_profile.add(t.kind, t.name, static_cast<double>(end - start) * 1e-6, t.bytes);
  }
  m_timed.clear();
}

void ClStream::queue_drained() {
  m_done = m_seq;
  for (StagingBlock& b : m_staging) b.used = 0;
  m_staged_bytes = 0;
  if (m_multi) {
    for (cl_event e : m_deps) clReleaseEvent(e);
    m_deps.clear();
  }
  if (m_profiling) collect_profile();
}

unsigned char* ClStream::idle_mapping(cl_mem buffer) {
  if (!m_host_mapped || m_external > m_done) return nullptr;
  const auto use = m_last_use.find(buffer);
  if (use != m_last_use.end() && use->second > m_done) return nullptr;
  auto it = m_mapped.find(buffer);
  if (it != m_mapped.end()) return it->second;
  if (!queue_idle()) return nullptr;  // a blocking map would wait for the queue's commands
  size_t size = 0;
  if (clGetMemObjectInfo(buffer, CL_MEM_SIZE, sizeof size, &size, nullptr) != CL_SUCCESS || size == 0) return nullptr;
  // Mapped for good: on host-unified memory the mapping is the buffer's own storage, which the
  // device's kernels use in place. The queue is idle, so the blocking map waits for nothing.
  cl_int err = CL_SUCCESS;
  void* host = clEnqueueMapBuffer(m_q0, buffer, CL_TRUE, CL_MAP_READ | CL_MAP_WRITE, 0, size, 0, nullptr, nullptr,
                                  &err);
  if (err != CL_SUCCESS || host == nullptr) return nullptr;
  return m_mapped.emplace(buffer, static_cast<unsigned char*>(host)).first->second;
}

void ClStream::host_copy_done(const char* name, uint64_t bytes, double ms) {
  if (m_profiling) m_profile.add(ProfileKind::transfer, name, ms, bytes);
}

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

cudaError_t ClStream::synchronize() { return drain("cudaDeviceSynchronize"); }

cudaError_t ClStream::finish_queued(const char* what) {
  // Commands are counted only on host-mapped devices; elsewhere the queue is asked.
  if (m_host_mapped && queue_idle()) return cudaSuccess;
  return drain(what);
}

cudaError_t ClStream::drain(const char* what) {
  cudaError_t e = cudaSuccess;
  if (m_multi) {
    e = wait_for_events(m_wait, wait_count(), wait_list(), what);
  } else {
    e = finish_queue(m_wait, m_q0, what);
  }
  queue_drained();
  return e;
}

unsigned char* ClStream::stage(const void* src, size_t bytes) {
  const size_t need = (bytes + 63) & ~size_t(63);
  for (StagingBlock& b : m_staging) {
    if (b.size - b.used >= need) {
      unsigned char* p = b.data.get() + b.used;
      b.used += need;
      std::memcpy(p, src, bytes);
      return p;
    }
  }
  StagingBlock b;
  b.size = std::max(k_staging_block, need);
  b.data.reset(new unsigned char[b.size]);
  b.used = need;
  std::memcpy(b.data.get(), src, bytes);
  unsigned char* p = b.data.get();
  m_staging.push_back(std::move(b));
  return p;
}

cudaError_t ClStream::enqueue_write(cl_mem dst, size_t offset, const void* src, size_t bytes, const char* name,
                                    bool may_map) {
  // Only while the queue is busy: on an idle queue the write goes as a command, which wakes the
  // implementation's worker threads ahead of the launch that usually follows (measured: a memcpy
  // there made the overhead bench's write-launch-read cycle ~20% slower, the launch then waking
  // them); while the queue is busy they are awake anyway.
  if (unsigned char* host = may_map && !queue_idle() ? idle_mapping(dst) : nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    std::memcpy(host + offset, src, bytes);
    host_copy_done(name, bytes, ms_since(t0));
    return cudaSuccess;
  }
  if (m_host_mapped) command({dst});
  const bool staged = bytes <= k_stage_limit;
  if (staged && m_staged_bytes + bytes > k_staging_cap) {
    const cudaError_t e = synchronize();
    if (e != cudaSuccess) return e;
  }
  const void* from = staged ? stage(src, bytes) : src;
  if (staged) m_staged_bytes += bytes;
  // Unstaged copies must finish before returning (src is the caller's); staged ones need an event
  // only for ordering/profiling.
  const bool want_event = needs_event() || !staged;
  cl_event ev = nullptr;
  const cl_int err = clEnqueueWriteBuffer(m_q0, dst, CL_FALSE, offset, bytes, from, wait_count(), wait_list(),
                                          want_event ? &ev : nullptr);
  if (err != CL_SUCCESS) return cl_fail("clEnqueueWriteBuffer", err);
  if (!staged) {
    clFlush(m_q0);
    const cudaError_t e = wait_for_events(m_wait, 1, &ev, "cudaMemcpy HostToDevice");
    if (m_profiling && e == cudaSuccess) {
      m_timed.push_back(Timed{{ev}, ProfileKind::transfer, name, bytes});
    } else {
      clReleaseEvent(ev);
    }
    // This write was the newest command: everything before it is complete too.
    if (e == cudaSuccess) queue_drained();
    return e;
  }
  if (want_event) command_done({ev}, ProfileKind::transfer, name, bytes);
  if (m_multi) clFlush(m_q0);
  return cudaSuccess;
}

cudaError_t ClStream::create_buffer(size_t bytes, BufferHandle* out) {
  cl_int err = CL_SUCCESS;
  // Host-visible storage where the host may map it (idle_mapping): the same memory on such a device.
  const cl_mem_flags flags = CL_MEM_READ_WRITE | (m_host_mapped ? CL_MEM_ALLOC_HOST_PTR : 0);
  cl_mem m = clCreateBuffer(m_context, flags, bytes, nullptr, &err);
  if (!m) return cl_fail("cudaMalloc(" + std::to_string(bytes) + "): clCreateBuffer", err);
  *out = m;
  // Mapped now while the queue is idle (cudaMalloc usually comes before the work): later, a
  // first map would have to wait for a moment when it is.
  if (m_host_mapped && queue_idle()) idle_mapping(m);
  return cudaSuccess;
}

cudaError_t ClStream::create_kernel_buffer(size_t bytes, cl_mem* out) {
  cl_int err = CL_SUCCESS;
  *out = clCreateBuffer(m_context, CL_MEM_READ_WRITE, bytes, nullptr, &err);
  return *out ? cudaSuccess : cl_fail("kernel argument buffer(" + std::to_string(bytes) + "): clCreateBuffer", err);
}

void ClStream::release_buffer(BufferHandle buffer) {
  cl_mem m = static_cast<cl_mem>(buffer);
  auto it = m_sub_buffers.find(m);
  if (it != m_sub_buffers.end()) {
    for (auto& sub : it->second) clReleaseMemObject(sub.second);
    m_sub_buffers.erase(it);
  }
  auto mapped = m_mapped.find(m);
  if (mapped != m_mapped.end()) {
    clEnqueueUnmapMemObject(m_q0, m, mapped->second, 0, nullptr, nullptr);
    m_mapped.erase(mapped);
    command({});
  }
  m_last_use.erase(m);  // the handle may come back for another buffer
  // OpenCL keeps the storage alive until the commands already queued on it complete.
  clReleaseMemObject(m);
}

cudaError_t ClStream::write(BufferHandle dst, size_t offset, const void* src, size_t bytes) {
  return enqueue_write(static_cast<cl_mem>(dst), offset, src, bytes, "HtoD", true);
}

cudaError_t ClStream::write_args(cl_mem dst, const void* src, size_t bytes) {
  // Argument buffers belong to kernels, which release them without the stream: never mapped.
  return enqueue_write(dst, 0, src, bytes, "HtoD(args)", false);
}

cudaError_t ClStream::read(BufferHandle src, size_t offset, void* dst, size_t bytes) {
  // Where device memory is the host's, a read after commands waits for the queue and copies from
  // the mapping: CUDA's cudaMemcpy waits for the whole stream anyway, and the read command it saves
  // costs a round trip through the implementation's workers (PoCL wakes every worker for each
  // command). Frenet's host part per cycle on the whole device: 0.086-0.089 -> 0.062-0.076 ms.
  if (m_host_mapped && !queue_idle()) {
    const cudaError_t e = drain("cudaMemcpy DeviceToHost");
    if (e != cudaSuccess) return e;
  }
  if (unsigned char* host = idle_mapping(static_cast<cl_mem>(src))) {
    const auto t0 = std::chrono::steady_clock::now();
    std::memcpy(dst, host + offset, bytes);
    host_copy_done("DtoH", bytes, ms_since(t0));
    return cudaSuccess;
  }
  cl_event ev = nullptr;
  // `block` lets the implementation wait inside a blocking read (its cheapest path); `poll`
  // enqueues without blocking and spins on the event.
  const bool blocking = m_wait == WaitStrategy::block;
  const bool want_event = !blocking || m_profiling;
  if (m_host_mapped) command({static_cast<cl_mem>(src)});
  cl_int err = clEnqueueReadBuffer(m_q0, static_cast<cl_mem>(src), blocking ? CL_TRUE : CL_FALSE, offset, bytes, dst,
                                   wait_count(), wait_list(), want_event ? &ev : nullptr);
  if (err != CL_SUCCESS) {
    if (ev) clReleaseEvent(ev);
    if (blocking && err == CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST) {
      return fail(cudaErrorLaunchFailure, cl_failure("cudaMemcpy DeviceToHost: an earlier command failed", err));
    }
    return cl_fail("cudaMemcpy DeviceToHost: clEnqueueReadBuffer", err);
  }
  cudaError_t e = cudaSuccess;
  if (!blocking) {
    clFlush(m_q0);
    e = wait_for_events(m_wait, 1, &ev, "cudaMemcpy DeviceToHost");
  }
  if (ev) {
    if (m_profiling && e == cudaSuccess) {
      m_timed.push_back(Timed{{ev}, ProfileKind::transfer, "DtoH", bytes});
    } else {
      clReleaseEvent(ev);
    }
  }
  // The read was the newest command and the queue is in order (or every command was chained to
  // its predecessor): everything before it is complete as well.
  if (e == cudaSuccess) queue_drained();
  return e;
}

cudaError_t ClStream::copy(BufferHandle src, size_t src_offset, BufferHandle dst, size_t dst_offset, size_t bytes) {
  if (m_host_mapped) command({static_cast<cl_mem>(src), static_cast<cl_mem>(dst)});
  cl_event ev = nullptr;
  const cl_int err = clEnqueueCopyBuffer(m_q0, static_cast<cl_mem>(src), static_cast<cl_mem>(dst), src_offset,
                                         dst_offset, bytes, wait_count(), wait_list(), needs_event() ? &ev : nullptr);
  if (err != CL_SUCCESS) return cl_fail("cudaMemcpy DeviceToDevice: clEnqueueCopyBuffer", err);
  if (needs_event()) command_done({ev}, ProfileKind::transfer, "DtoD", bytes);
  clFlush(m_q0);
  return cudaSuccess;
}

cudaError_t ClStream::fill(BufferHandle dst, size_t offset, unsigned char value, size_t bytes) {
  if (unsigned char* host = !queue_idle() ? idle_mapping(static_cast<cl_mem>(dst)) : nullptr) {  // as a write
    const auto t0 = std::chrono::steady_clock::now();
    std::memset(host + offset, value, bytes);
    host_copy_done("memset", bytes, ms_since(t0));
    return cudaSuccess;
  }
  if (m_host_mapped) command({static_cast<cl_mem>(dst)});
  cl_event ev = nullptr;
  const cl_int err = clEnqueueFillBuffer(m_q0, static_cast<cl_mem>(dst), &value, 1, offset, bytes, wait_count(),
                                         wait_list(), needs_event() ? &ev : nullptr);
  if (err != CL_SUCCESS) return cl_fail("cudaMemset: clEnqueueFillBuffer", err);
  if (needs_event()) command_done({ev}, ProfileKind::transfer, "memset", bytes);
  clFlush(m_q0);
  return cudaSuccess;
}

cudaError_t ClStream::enqueue_kernel(cl_kernel kernel, const NdRange& range, const char* name,
                                     const std::vector<cl_mem>& uses) {
  if (m_host_mapped) {
    command({});
    for (cl_mem m : uses) m_last_use[m] = m_seq;
  }
  if (!m_multi) {
    cl_event ev = nullptr;
    const cl_int err = clEnqueueNDRangeKernel(m_q0, kernel, range.work_dim, nullptr, range.global, range.local, 0,
                                              nullptr, m_profiling ? &ev : nullptr);
    if (err != CL_SUCCESS) return cl_fail(std::string("launch of kernel '") + name + "': clEnqueueNDRangeKernel", err);
    if (m_profiling) command_done({ev}, ProfileKind::kernel, name, 0);
    if (m_flush_launches) clFlush(m_q0);
    return cudaSuccess;
  }
  split_dim0(range, static_cast<unsigned>(m_queues.size()), m_chunks.data());
  if (!chunks_fit_size_t(m_chunks.data(), static_cast<unsigned>(m_chunks.size()), m_address_bits)) {
    return fail(cudaErrorInvalidConfiguration,
                std::string("launch of kernel '") + name + "' over " + std::to_string(m_queues.size()) +
                    " sub-devices: its global offsets (which carry the split's geometry) pass the device's " +
                    std::to_string(m_address_bits) + "-bit size_t; use fewer clusters or a smaller grid");
  }
  std::vector<cl_event> events;
  events.reserve(m_queues.size());
  for (size_t i = 0; i < m_queues.size(); ++i) {
    if (m_chunks[i].global0 == 0) continue;  // fewer work-groups than sub-devices
    size_t offset[3] = {m_chunks[i].offset0, 0, 0};
    size_t global[3] = {m_chunks[i].global0, range.global[1], range.global[2]};
    cl_event ev = nullptr;
    const cl_int err = clEnqueueNDRangeKernel(m_queues[i], kernel, range.work_dim, offset, global, range.local,
                                              wait_count(), wait_list(), &ev);
    if (err != CL_SUCCESS) {
      for (cl_event e : events) clReleaseEvent(e);
      // Commands already enqueued stay ordered: wait for them before reporting.
      for (size_t j = 0; j < i; ++j) clFinish(m_queues[j]);
      return cl_fail(std::string("launch of kernel '") + name + "' on sub-device " + std::to_string(i) +
                         ": clEnqueueNDRangeKernel",
                     err);
    }
    events.push_back(ev);
  }
  for (cl_command_queue q : m_queues) clFlush(q);
  command_done(std::move(events), ProfileKind::kernel, name, 0);
  return cudaSuccess;
}

cudaError_t ClStream::sub_buffer(cl_mem parent, size_t parent_size, size_t offset, cl_mem* out) {
  if (offset % m_align != 0) {
    return fail(cudaErrorMisalignedAddress,
                "offset " + std::to_string(offset) + " into its allocation is not a multiple of the device's " +
                    std::to_string(m_align) +
                    "-byte base address alignment (CL_DEVICE_MEM_BASE_ADDR_ALIGN), so no sub-buffer can start there");
  }
  auto& subs = m_sub_buffers[parent];
  for (auto& sub : subs) {
    if (sub.first == offset) {
      *out = sub.second;
      return cudaSuccess;
    }
  }
  cl_buffer_region region{offset, parent_size - offset};
  cl_int err = CL_SUCCESS;
  cl_mem m = clCreateSubBuffer(parent, CL_MEM_READ_WRITE, CL_BUFFER_CREATE_TYPE_REGION, &region, &err);
  if (!m) return cl_fail("clCreateSubBuffer(offset " + std::to_string(offset) + ")", err);
  subs.emplace_back(offset, m);
  *out = m;
  return cudaSuccess;
}

}  // namespace gc2cl
