// The launch translator: one `K<<<grid, block>>>(args);` statement becomes the helper-runtime call
// of docs/contracts.md (gc2cl::launch with global_arg / scalar_arg / packed_arg), laid out over the
// same number of lines as the original statement so that the host file keeps its line numbers.
#pragma once
#include <string>
#include <vector>

#include "structure.h"
#include "translate/kernel_plan.h"

namespace gc2cl {

// The call text for `launch` of the kernel described by `plan`. `indent` is the indentation of
// continuation lines; `lines` the number of lines the original statement spans (>= 1);
// `first_col` the column the statement starts at.
std::string launch_call_text(const KernelPlan& plan, const Launch& launch, const std::string& indent,
                             int lines, std::size_t first_col);

// For a kernel that is not translated: a call that keeps the host compiling and fails at run time
// (recorded for cudaGetLastError), with the reason in a comment.
std::string unsupported_launch_text(const Launch& launch, const std::string& cl_name,
                                    const std::string& indent, int lines, std::size_t first_col);

// Lays `chunks` out filled to 100 columns; when that needs fewer than `lines` lines they are
// spread over exactly `lines` lines instead (the original statement's line count). Continuation
// lines start with `indent`.
std::string layout_chunks(const std::vector<std::string>& chunks, const std::string& indent,
                          int lines, std::size_t first_col);

}  // namespace gc2cl
