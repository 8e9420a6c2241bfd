// reference_launch.h: how the CPU reference runs a kernel launch. Blocks run one after the other.
// A kernel without barriers runs its threads in a plain loop; a kernel the cuda-cpu-reference ruleset
// marked cooperative (it calls __syncthreads or a warp primitive) runs each block's threads as
// fibers on one OS thread (reference_fiber_switch.h), switched only at barriers, so a barrier means
// what it means on CUDA and every run is deterministic (fibers are resumed in thread-index order).
#ifndef GC2CL_REFERENCE_LAUNCH_H
#define GC2CL_REFERENCE_LAUNCH_H

#include <sys/mman.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "reference_fiber_switch.h"

struct dim3 {
  unsigned int x, y, z;
  constexpr dim3(unsigned int vx = 1U, unsigned int vy = 1U, unsigned int vz = 1U)
      : x(vx), y(vy), z(vz) {}
};
struct uint3 {
  unsigned int x, y, z;
};

namespace gc2cl_ref {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "gc2cl reference: %s\n", what);
  std::exit(70);
}

// The kernel running now (nullptr: host code), for the message below.
inline const char* g_kernel = nullptr;

// A CPU traps on an integer division by zero (or INT_MIN / -1); a GPU does not, CUDA leaves the
// result undefined. Such an input has no defined answer to compare against: exit 76 with the
// kernel's name, which verify reports as "not comparable", never as a pass or a translation bug.
// In host code it is undefined behaviour in C++ as well: the same "not comparable".
inline void on_sigfpe(int) {
  const char head[] = "gc2cl reference: integer division by zero in ";
  const char* what = g_kernel != nullptr ? g_kernel : "the export's host code";
  const char* tail = g_kernel != nullptr ? " (undefined in CUDA, where a GPU does not trap)\n"
                                         : " (undefined behaviour in C++)\n";
  if (write(2, head, sizeof head - 1) >= 0 && write(2, what, std::strlen(what)) >= 0) {
    (void)!write(2, tail, std::strlen(tail));
  }
  _exit(76);
}
struct SigfpeReport {
  SigfpeReport() { std::signal(SIGFPE, on_sigfpe); }
};
inline SigfpeReport g_sigfpe_report;

// The builtins of the thread running now (threadIdx & co. are macros over these).
struct Builtins {
  dim3 grid, block;
  uint3 block_idx{0, 0, 0}, thread_idx{0, 0, 0};
};
inline Builtins g_now;

// Kernels that need barriers, by name, marked by the ruleset's GC2CL_REF_COOPERATIVE(kernel) after
// their body. A name shared by kernels of two TUs only makes the other one run as fibers too,
// which is slower, never wrong.
inline std::set<std::string>& cooperative_kernels() {
  static std::set<std::string> kernels;
  return kernels;
}
inline bool mark_cooperative(const char* kernel) {
  cooperative_kernels().insert(kernel);
  return true;
}

// ---- fibers -------------------------------------------------------------------------------------
enum class Wait { None, Block, Warp, Done };

struct Fiber {
  FiberContext context;
  uint3 thread_idx;
  Wait wait = Wait::None;
};

struct Cooperative {
  FiberContext scheduler;
  std::vector<Fiber> fibers;
  std::size_t current = 0;
  std::vector<std::uint64_t> warp_slots;  // one 64-bit slot per thread for shuffles and ballots
};
inline Cooperative* g_cooperative = nullptr;  // non-null while a cooperative block runs

// Fiber stacks: mapped once with MAP_NORESERVE, reused by every block; only touched pages cost.
constexpr std::size_t k_stack_bytes = std::size_t{1} << 20;
inline std::vector<void*>& stack_pool() {
  static std::vector<void*> pool;
  return pool;
}
inline void* stack_for(std::size_t i) {
  std::vector<void*>& pool = stack_pool();
  while (pool.size() <= i) {
    void* s = mmap(nullptr, k_stack_bytes, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_STACK, -1, 0);
    if (s == MAP_FAILED) fail("cannot map a fiber stack");
    pool.push_back(s);
  }
  return pool[i];
}

// Suspends the running fiber until the scheduler releases `wait`.
inline void suspend(Wait wait) {
  Cooperative* c = g_cooperative;
  if (c == nullptr) {
    fail("a barrier or warp primitive in a kernel not marked cooperative (a __device__ helper with "
         "a barrier? add its name to rulesets/cuda-cpu-reference/rules/kernels/cooperative.yaml)");
  }
  Fiber& f = c->fibers[c->current];
  f.wait = wait;
  fiber_switch(&f.context, &c->scheduler);
  g_now.thread_idx = f.thread_idx;
}

using Body = void (*)(void*);
struct FiberStart {
  Body body;
  void* data;
};
inline FiberStart g_fiber_start;
// A fiber's first frame: runs the thread, then hands back to the scheduler for good.
[[noreturn]] inline void fiber_entry() {
  g_fiber_start.body(g_fiber_start.data);
  Cooperative* c = g_cooperative;
  Fiber& f = c->fibers[c->current];
  f.wait = Wait::Done;
  fiber_switch(&f.context, &c->scheduler);  // never resumed
  __builtin_unreachable();
}

inline unsigned threads_per_block() { return g_now.block.x * g_now.block.y * g_now.block.z; }

// Releases a warp when every lane still running waits at a warp primitive; else a block barrier
// when every thread still running waits at one. Anything else cannot make progress: fail loudly.
inline bool release(Cooperative& c) {
  bool any_warp = false;
  const std::size_t n = c.fibers.size();
  for (std::size_t w = 0; w < n; w += 32) {
    const std::size_t end = w + 32 < n ? w + 32 : n;
    bool all = true, some = false;
    for (std::size_t i = w; i < end; ++i) {
      if (c.fibers[i].wait == Wait::Done) continue;
      if (c.fibers[i].wait == Wait::Warp) some = true; else all = false;
    }
    if (some && all) {
      for (std::size_t i = w; i < end; ++i) {
        if (c.fibers[i].wait == Wait::Warp) c.fibers[i].wait = Wait::None;
      }
      any_warp = true;
    }
  }
  if (any_warp) return true;
  bool any_block = false;
  for (Fiber& f : c.fibers) {
    if (f.wait == Wait::Warp) fail("threads wait at a warp primitive that part of their warp never reaches");
    if (f.wait == Wait::Block) any_block = true;
  }
  if (!any_block) return false;
  for (Fiber& f : c.fibers) {
    if (f.wait == Wait::Block) f.wait = Wait::None;
  }
  return true;
}

template <class F>
void run_block_cooperative(F& thread_body) {
  Cooperative c;
  const dim3 b = g_now.block;
  c.fibers.resize(threads_per_block());
  c.warp_slots.assign(c.fibers.size(), 0);
  std::size_t i = 0;
  for (unsigned z = 0; z < b.z; ++z)
    for (unsigned y = 0; y < b.y; ++y)
      for (unsigned x = 0; x < b.x; ++x, ++i) {
        c.fibers[i].thread_idx = uint3{x, y, z};
        fiber_prepare(&c.fibers[i].context, stack_for(i), k_stack_bytes, fiber_entry);
      }
  g_cooperative = &c;
  g_fiber_start = {[](void* p) { (*static_cast<F*>(p))(); }, &thread_body};
  do {
    for (i = 0; i < c.fibers.size(); ++i) {
      Fiber& f = c.fibers[i];
      if (f.wait != Wait::None) continue;
      c.current = i;
      g_now.thread_idx = f.thread_idx;
      fiber_switch(&c.scheduler, &f.context);
    }
  } while (release(c));
  g_cooperative = nullptr;
}

template <class F>
void run_block_loop(F& thread_body) {
  const dim3 b = g_now.block;
  for (unsigned z = 0; z < b.z; ++z)
    for (unsigned y = 0; y < b.y; ++y)
      for (unsigned x = 0; x < b.x; ++x) {
        g_now.thread_idx = uint3{x, y, z};
        thread_body();
      }
}

// GC2CL_LAUNCH_LOG=FILE: each launch appends its kernel's name to FILE, one line, written before
// the kernel runs and flushed, when it differs from the previous launch's: verify reads which
// kernels ran and, after a crash, the one launched last. The translation's runtime writes the same.
inline void log_launch(const char* kernel) {
  static std::FILE* const log = [] {
    const char* path = std::getenv("GC2CL_LAUNCH_LOG");
    return path != nullptr && *path != '\0' ? std::fopen(path, "a") : nullptr;
  }();
  static std::string last;
  if (log == nullptr || last == kernel) return;
  last = kernel;
  std::fprintf(log, "%s\n", kernel);
  std::fflush(log);
}

bool record_launch_error(dim3 grid, dim3 block);  // cuda_reference.h: CUDA's launch checks
bool is_device(const void* p);                    // cuda_reference.h: inside a device allocation

// A kernel dereferences its pointer arguments on the device, where a host address is an illegal
// one (and the translation refuses the launch): the reference would read host memory happily and
// disagree with the translation for a reason that is no kernel's, so it stops and says why.
template <class T>
void check_device_argument(const char* kernel, std::size_t index, const T& value) {
  if constexpr (std::is_pointer_v<T> && std::is_object_v<std::remove_pointer_t<T>>) {
    if (value == nullptr || is_device(const_cast<const void*>(static_cast<const volatile void*>(value)))) return;
    std::string why = std::string("kernel ") + kernel + ": argument " + std::to_string(index) +
                      " is not device memory (inside no cudaMalloc allocation), an illegal address on CUDA. "
                      "An entry point whose own array parameters go to kernels takes device pointers "
                      "(MEX gpuArray I/O).";
    fail(why.c_str());
  }
}

// `kernel<<<grid, block[, shared, stream]>>>(args...)` becomes
// `gc2cl_ref::launch("kernel", [](auto... a) { kernel(a...); }, grid, block[, ...])(args...)`: the
// arguments are evaluated once, at the launch, as CUDA does; every thread calls the kernel with
// copies of them, so overloads resolve as they do in CUDA.
template <class Call>
struct KernelCall {
  const char* name;
  Call call;
  dim3 grid, block;
  template <class... A>
  void operator()(A&&... args) const {
    if (record_launch_error(grid, block)) return;
    const std::tuple<std::decay_t<A>...> values(std::forward<A>(args)...);
    std::apply([&](const auto&... v) {
      std::size_t index = 0;
      (check_device_argument(name, index++, v), ...);
    }, values);
    log_launch(name);
    auto thread_body = [&] { std::apply(call, values); };
    const bool cooperative = cooperative_kernels().count(name) != 0;
    const Builtins saved = g_now;
    const char* const outer = g_kernel;
    g_kernel = name;
    g_now.grid = grid;
    g_now.block = block;
    for (unsigned z = 0; z < grid.z; ++z)
      for (unsigned y = 0; y < grid.y; ++y)
        for (unsigned x = 0; x < grid.x; ++x) {
          g_now.block_idx = uint3{x, y, z};
          if (cooperative) run_block_cooperative(thread_body);
          else run_block_loop(thread_body);
        }
    g_now = saved;
    g_kernel = outer;
  }
};

template <class Call, class... Rest>
KernelCall<Call> launch(const char* name, Call call, dim3 grid, dim3 block, Rest...) {
  return KernelCall<Call>{name, call, grid, block};
}

// ---- barriers and warp primitives -------------------------------------------------------------
inline unsigned linear_thread() {
  return g_now.thread_idx.x + g_now.block.x * (g_now.thread_idx.y + g_now.block.y * g_now.thread_idx.z);
}
inline void barrier() { suspend(Wait::Block); }
inline void warp_barrier() { suspend(Wait::Warp); }

// Every lane publishes a 64-bit value, the warp meets, each lane reads the slot it asks for, the
// warp meets again (so no lane overwrites a slot another still has to read).
template <class Pick>
std::uint64_t warp_exchange(std::uint64_t mine, Pick pick) {
  if (g_cooperative == nullptr) suspend(Wait::Warp);  // fails with the explanation
  std::vector<std::uint64_t>& slots = g_cooperative->warp_slots;
  const unsigned me = linear_thread();
  slots[me] = mine;
  warp_barrier();
  const std::uint64_t got = pick(me, slots);
  warp_barrier();
  return got;
}

}  // namespace gc2cl_ref

#endif  // GC2CL_REFERENCE_LAUNCH_H
