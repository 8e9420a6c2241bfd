// Half precision in kernels as storage: OpenCL C 1.2 without cl_khr_fp16 (PoCL CPU, Kalray) can
// hold `half` in memory and convert with the core vload_half / vstore_half_rte, but cannot declare
// half values or compute on them. So, in a kernel body:
//   a read of a half buffer      x[i]         -> vload_half(0, &x[i])            (exact, a float)
//   a store to a half buffer     x[i] = v;    -> gc2cl_store_half(&x[i], v);     (rounds to nearest
//                                                                                  even, from float
//                                                                                  or double)
//   a half local                 __half h;    -> float h; each `h = v;` rounds: h = gc2cl_to_half(v);
//   a conversion                 static_cast<__half>(v) -> gc2cl_to_half(v)      (CUDA's __float2half
//                                                                                  / __double2half)
// Arithmetic then runs in float and each stored or assigned result is rounded once: with float's
// 24-bit significand (>= 2 x 11 + 2) that equals CUDA's half result for one +, -, *, / and differs
// by at most CUDA's own rounding of the intermediates for longer expressions.
// Anything else a half buffer is used for (passed on, pointer arithmetic, compound assignment) is
// reported; a `__half` token the rewrite leaves is reported by the warp/half rule.
#pragma once
#include <string>
#include <vector>

#include "span.h"

namespace gc2cl {

struct HalfEdit {
  Span span;
  std::string text;
};

struct HalfRewrite {
  std::vector<HalfEdit> edits;  // in order: zero-length insertions at one offset keep this order
  std::string unsupported;      // why the kernel cannot be rewritten; "" when it can
};

// `buffers`: half pointer/array parameters, subscripted as NAME[i]; `emx_buffers`: half emxArrays
// passed by value, subscripted as NAME.data[i] (flattened to NAME_data by the split).
HalfRewrite rewrite_half_storage(const std::string& code_view, Span body,
                                 const std::vector<std::string>& buffers,
                                 const std::vector<std::string>& emx_buffers);

}  // namespace gc2cl
