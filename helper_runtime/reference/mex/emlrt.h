// emlrt.h stand-in for `gc2cl verify` only: what MEX-target GPU Coder code calls of MATLAB's
// runtime library, enough to run an entry point outside MATLAB. Both verify builds (reference and
// translation) see this same header, so they stay comparable; nothing else ships it. Bookkeeping
// calls do nothing, allocation is the C heap, errors print and exit (75), emlrtRandn is a fixed
// seeded generator.
#ifndef GC2CL_VERIFY_EMLRT_H
#define GC2CL_VERIFY_EMLRT_H

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "matrix.h"

#ifndef CODEGEN_EXPORT_SYM
#define CODEGEN_EXPORT_SYM
#endif

typedef void* emlrtCTX;
typedef const void* emlrtConstCTX;
struct emlrtStack {
  const void* site;
  emlrtCTX tls;
  const emlrtStack* prev;
};
struct emlrtContext {
  bool bFirstTime;
  bool bInitialized;
  unsigned int fVersionInfo;
  void* fErrorFunction;
  const char* fFunctionName;
  const void* fRTCallStack;
  bool bDebugMode;
  unsigned int fSigWrd[4];
  void* fSigMem;
};
// Source-location records of run-time checks: their fields are only ever printed.
struct emlrtRTEInfo {
  int lineNo;
  int colNo;
  const char* fName;
  const char* pName;
};
struct emlrtMCInfo {
  int lineNo;
  int colNo;
  const char* fName;
  const char* pName;
};
struct emlrtMsgIdentifier {
  const char* fIdentifier;
  const emlrtMsgIdentifier* fParent;
  bool bParentIsCell;
};
struct emlrtRSInfo {
  int lineNo;
  const char* fcnName;
  const char* pathName;
};

namespace gc2cl_verify {
[[noreturn]] inline void mex_error(const char* what) {
  std::fprintf(stderr, "MATLAB runtime error (verify stand-in): %s\n", what ? what : "");
  std::exit(75);
}
}  // namespace gc2cl_verify

#define GC2CL_VERIFY_NOOP(name) \
  template <class... A>         \
  inline void name(A&&...) {}
GC2CL_VERIFY_NOOP(emlrtEnterRtStackR2012b)
GC2CL_VERIFY_NOOP(emlrtLeaveRtStackR2012b)
GC2CL_VERIFY_NOOP(emlrtClearAllocCountR2012b)
GC2CL_VERIFY_NOOP(emlrtLicenseCheckR2012b)
GC2CL_VERIFY_NOOP(emlrtLicenseCheckR2022a)
GC2CL_VERIFY_NOOP(emlrtExitTimeCleanup)
GC2CL_VERIFY_NOOP(emlrtPushHeapReferenceStackR2012b)
GC2CL_VERIFY_NOOP(emlrtPushHeapReferenceStackR2021a)
GC2CL_VERIFY_NOOP(emlrtPushHeapReferenceStackEmxArray)
GC2CL_VERIFY_NOOP(emlrtHeapReferenceStackEnterFcnR2012b)
GC2CL_VERIFY_NOOP(emlrtHeapReferenceStackLeaveFcnR2012b)
GC2CL_VERIFY_NOOP(emlrtCreateRootTLSR2022a)
GC2CL_VERIFY_NOOP(mexFunctionCreateRootTLS)
GC2CL_VERIFY_NOOP(emlrtMEXProfilingFunctionEntry)
GC2CL_VERIFY_NOOP(emlrtMEXProfilingFunctionExit)
GC2CL_VERIFY_NOOP(emlrtMEXProfilingStatement)
GC2CL_VERIFY_NOOP(mwGpuCoderRuntimeLog)
GC2CL_VERIFY_NOOP(emlrtRemoveHeapReference)
GC2CL_VERIFY_NOOP(emlrtInitGPU)
GC2CL_VERIFY_NOOP(emlrtCleanupOnException)
#undef GC2CL_VERIFY_NOOP
inline void emlrtDestroyRootTLS(emlrtCTX* tls) { *tls = nullptr; }
// True on the first call in the process (the MEX file's first load): PROJECT_initialize runs its
// one-time set-up (PROJECT_once) behind it.
inline bool emlrtFirstTimeR2012b(emlrtCTX) {
  static bool first = true;
  const bool was = first;
  first = false;
  return was;
}

// tic/toc: a monotonic clock, seconds and nanoseconds as doubles; 0 = success.
struct emlrtTimespec {
  double tv_sec;
  double tv_nsec;
};
inline int emlrtClockGettimeMonotonic(emlrtTimespec* t) {
  timespec now;
  if (clock_gettime(CLOCK_MONOTONIC, &now) != 0) return -1;
  t->tv_sec = static_cast<double>(now.tv_sec);
  t->tv_nsec = static_cast<double>(now.tv_nsec);
  return 0;
}

// Calls back into MATLAB (feval of a MATLAB function, mxArray values): there is no MATLAB here, so
// the run that reaches one stops with exit 76, which verify reports as "not compared" with this
// reason. They only have to compile for an entry point that never reaches them.
namespace gc2cl_verify {
[[noreturn]] inline void needs_matlab(const char* what) {
  std::fprintf(stderr, "calls into MATLAB (%s), which a run outside MATLAB cannot do\n", what);
  std::exit(76);
}
// Stands for whatever pointer a call site expects (mxArray*, a data pointer); never returned.
struct AnyPointer {
  template <class T>
  operator T*() const { return nullptr; }
};
}  // namespace gc2cl_verify
#define GC2CL_VERIFY_CALLS_MATLAB(name) \
  template <class... A>                 \
  [[noreturn]] inline gc2cl_verify::AnyPointer name(A&&...) { gc2cl_verify::needs_matlab(#name); }
GC2CL_VERIFY_CALLS_MATLAB(emlrtCallMATLABR2012b)
GC2CL_VERIFY_CALLS_MATLAB(emlrtAlias)
GC2CL_VERIFY_CALLS_MATLAB(emlrtAssign)
GC2CL_VERIFY_CALLS_MATLAB(emlrtDestroyArray)
GC2CL_VERIFY_CALLS_MATLAB(emlrtCreateDoubleScalar)
GC2CL_VERIFY_CALLS_MATLAB(emlrtCreateCharArray)
GC2CL_VERIFY_CALLS_MATLAB(emlrtInitCharArrayR2013a)
GC2CL_VERIFY_CALLS_MATLAB(emlrtCheckVsBuiltInR2012b)
GC2CL_VERIFY_CALLS_MATLAB(emlrtImportArrayR2015b)
GC2CL_VERIFY_CALLS_MATLAB(emlrtImportCharArrayR2015b)
GC2CL_VERIFY_CALLS_MATLAB(emlrtCheckBuiltInR2012b)
GC2CL_VERIFY_CALLS_MATLAB(emlrtMxGetData)
#undef GC2CL_VERIFY_CALLS_MATLAB

inline void* emlrtMallocMex(std::size_t bytes) { return std::malloc(bytes ? bytes : 1); }
inline void* emlrtCallocMex(std::size_t n, std::size_t size) { return std::calloc(n ? n : 1, size ? size : 1); }
inline void emlrtFreeMex(void* p) { std::free(p); }

// emxArray headers (emxInit_*/emxFree_*) and emxEnsureCapacity's size check.
inline void* emlrtMallocEmxArray(std::size_t bytes) { return std::calloc(1, bytes ? bytes : 1); }
inline void emlrtFreeEmxArray(void* p) { std::free(p); }
template <class... A>
inline std::size_t emlrtSizeMulR2012b(std::size_t a, std::size_t b, A&&...) {
  if (b != 0 && a > static_cast<std::size_t>(-1) / b) gc2cl_verify::mex_error("size overflow");
  return a * b;
}
template <class... A>
[[noreturn]] void emlrtHeapAllocationErrorR2012b(A&&...) { gc2cl_verify::mex_error("out of memory"); }
template <class... A>
[[noreturn]] void emlrtDivisionByZeroErrorR2012b(A&&...) { gc2cl_verify::mex_error("division by zero"); }

// GPU Coder calls it after a failed CUDA call with the error's name and text.
[[noreturn]] inline void emlrtThinCUDAError(unsigned int code, const char* name, const char* text,
                                            const char* where = "", emlrtCTX = nullptr) {
  std::fprintf(stderr, "CUDA error %u (%s: %s) in %s\n", code, name ? name : "?", text ? text : "?",
               where ? where : "?");
  gc2cl_verify::mex_error("CUDA error");
}
// The newer form: (whether an error occurred, context).
inline void emlrtThinCUDAError(bool failed, emlrtCTX) {
  if (failed) gc2cl_verify::mex_error("CUDA error");
}
template <class... A>
[[noreturn]] void emlrtCUDAError(A&&...) { gc2cl_verify::mex_error("CUDA error"); }
template <class... A>
[[noreturn]] void emlrtErrorWithMessageIdR2018a(A&&...) { gc2cl_verify::mex_error("run-time check failed"); }

// Standard normal numbers from a fixed generator (splitmix64 + Box-Muller): the same sequence in
// both builds, so entry points that draw them stay comparable.
inline void emlrtRandn(double* r, int n) {
  static std::uint64_t state = 0x5eedULL;
  auto next = [] {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < n; ++i) {
    const double u = 1.0 - next(), v = next();
    r[i] = std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }
}

#endif  // GC2CL_VERIFY_EMLRT_H
