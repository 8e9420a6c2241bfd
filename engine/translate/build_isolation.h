// For --check: when an emitted .cl fails to build, find the kernels that make it fail (each kernel
// is built alone, the others cut), report them unsupported and cut them, so that what is counted
// as translated always builds. The OpenCL compiler sits behind a callback (tests use a fake).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "cuda_split.h"

namespace gc2cl {

// Builds an OpenCL C text; returns true on success and fills `log` on failure.
using ClBuilder = std::function<bool(const std::string& cl_text, std::string* log)>;

struct IsolationResult {
  bool built = false;                  // the returned text builds
  std::string cl_text;                 // the .cl with the failing kernels cut
  std::vector<std::string> failing;    // kernels that do not build, in record order
  std::string log;                     // the first failing build log
};

// `kernels` are updated: failing ones get status "unsupported" and the reason "the OpenCL build
// fails: <first log line>". When the text still fails with every failing kernel cut (a helper or a
// type does not build), every kernel of the file is downgraded.
IsolationResult isolate_unbuildable_kernels(const std::string& cl_text, const ClBuilder& build,
                                            std::vector<KernelRecord>* kernels);

}  // namespace gc2cl
