// reference_fiber_switch.h: how the CPU reference switches between the fibers of a cooperative
// block. ucontext's swapcontext saves and restores the signal mask, a system call on every switch:
// measured on a stereo-disparity export's reference (perf), 95% of its run went to swapcontext,
// setcontext/getcontext and the kernel's sigprocmask, 5% to its kernels. On x86-64 a fiber switch
// is therefore a few instructions (the callee-saved registers, the stack pointer, MXCSR and the x87
// control word), as CPU CUDA runtimes do it; elsewhere, under AddressSanitizer (which must see
// stack switches), or with GC2CL_REF_UCONTEXT defined, ucontext stays.
#ifndef GC2CL_REFERENCE_FIBER_SWITCH_H
#define GC2CL_REFERENCE_FIBER_SWITCH_H

#include <cstddef>
#include <cstdint>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GC2CL_REF_UCONTEXT 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || !defined(__x86_64__)
#ifndef GC2CL_REF_UCONTEXT
#define GC2CL_REF_UCONTEXT 1
#endif
#endif

#ifdef GC2CL_REF_UCONTEXT
#include <ucontext.h>
#endif

namespace gc2cl_ref {

#ifndef GC2CL_REF_UCONTEXT

struct FiberContext {
  void* sp = nullptr;
};

// Saves the callee-saved state on the running stack, stores that stack's pointer in *from, loads
// `to` and restores what it saved there. One definition across the program's TUs (a COMDAT group).
extern "C" void gc2cl_ref_swap(void** from, void* to);
asm(R"(
  .pushsection .text.gc2cl_ref_swap,"axG",@progbits,gc2cl_ref_swap,comdat
  .globl gc2cl_ref_swap
  .hidden gc2cl_ref_swap
  .type gc2cl_ref_swap,@function
gc2cl_ref_swap:
  pushq %rbp
  pushq %rbx
  pushq %r12
  pushq %r13
  pushq %r14
  pushq %r15
  subq $16, %rsp
  stmxcsr 8(%rsp)
  fnstcw 12(%rsp)
  movq %rsp, (%rdi)
  movq %rsi, %rsp
  ldmxcsr 8(%rsp)
  fldcw 12(%rsp)
  addq $16, %rsp
  popq %r15
  popq %r14
  popq %r13
  popq %r12
  popq %rbx
  popq %rbp
  ret
  .size gc2cl_ref_swap, .-gc2cl_ref_swap
  .popsection
)");

// A fresh stack laid out as gc2cl_ref_swap leaves one: the floating-point controls of the caller,
// zeroed registers, and `entry` as the return address, 16-byte aligned as a call would leave it.
// `entry` must never return.
inline void fiber_prepare(FiberContext* f, void* stack, std::size_t bytes, void (*entry)()) {
  std::uintptr_t top = (reinterpret_cast<std::uintptr_t>(stack) + bytes) & ~std::uintptr_t{15};
  auto* p = reinterpret_cast<std::uint64_t*>(top);
  *--p = 0;                                            // keeps the return slot 16-byte aligned
  *--p = reinterpret_cast<std::uint64_t>(entry);       // where the first switch "returns" to
  for (int r = 0; r < 6; ++r) *--p = 0;                // rbp, rbx, r12-r15
  p -= 2;
  std::uint32_t mxcsr = 0;
  std::uint16_t fpucw = 0;
  asm volatile("stmxcsr %0" : "=m"(mxcsr));
  asm volatile("fnstcw %0" : "=m"(fpucw));
  auto* controls = reinterpret_cast<unsigned char*>(p);
  __builtin_memcpy(controls + 8, &mxcsr, sizeof mxcsr);
  __builtin_memcpy(controls + 12, &fpucw, sizeof fpucw);
  f->sp = p;
}

inline void fiber_switch(FiberContext* from, FiberContext* to) { gc2cl_ref_swap(&from->sp, to->sp); }

#else  // ucontext

struct FiberContext {
  ucontext_t context;
};

// getcontext "returns twice" for the compiler (like setjmp); kept out of line so the scheduler's
// loop variables are not thought clobbered. The saved context is only a template for makecontext.
__attribute__((noinline)) inline void fiber_prepare(FiberContext* f, void* stack, std::size_t bytes,
                                                    void (*entry)()) {
  getcontext(&f->context);
  f->context.uc_stack.ss_sp = stack;
  f->context.uc_stack.ss_size = bytes;
  f->context.uc_link = nullptr;  // entry never returns
  makecontext(&f->context, entry, 0);
}

inline void fiber_switch(FiberContext* from, FiberContext* to) { swapcontext(&from->context, &to->context); }

#endif

}  // namespace gc2cl_ref

#endif  // GC2CL_REFERENCE_FIBER_SWITCH_H
