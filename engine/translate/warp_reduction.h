// GPU Coder's warp-level reduction helpers, recognised by their fixed templates and rewritten into
// OpenCL C 1.2, which has no shuffles, votes or sub-groups:
//   shflDown1/shflDown2 (a __shfl_down_sync of one value)     -> dropped: the rewrite reads __local;
//   threadGroupReduction (a shuffle tree over one warp)       -> five rounds over __local lanes;
//   workGroupReduction (per-warp trees, __shared__ partials,  -> the partials in __local memory
//     and a second tree by warp 0)                               hoisted to the kernel, the second
//                                                                tree run by every warp (warp 0's
//                                                                kept) so all reach its barriers;
//   __ballot_sync in a kernel                                 -> gc2cl_ballot over __local votes;
//   __shfl*_sync, __any/__all_sync, __activemask, __syncwarp  -> gc2cl_device.h's __local forms.
// Warps stay CUDA's: 32 consecutive linear work-item ids, so the combine order, partial warps and
// the result are CUDA's for any work-group size. Every barrier must be reached by the whole group,
// so a kernel calling them under control flow not every work-item takes is reported instead (loops
// whose head names only their own variable and literals are taken alike by all).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "structure.h"

namespace gc2cl {

enum class WarpHelperKind { Shuffle, ThreadGroup, WorkGroup };

struct WarpHelper {
  WarpHelperKind kind = WarpHelperKind::Shuffle;
  std::string extra_params;  // appended to the emitted parameter list (", __local ulong *...")
  std::string call_args;     // appended to each call's argument list (", gc2cl_lanes")
};

struct WarpKernelRewrite {
  struct Edit {
    Span span;
    std::string text;
  };
  std::vector<Edit> edits;      // in the kernel body, by offset
  std::string hoisted;          // kernel-scope __local declarations, each line "\n  ..."
  std::string unsupported;      // why the kernel cannot be rewritten; "" when it can
};

class WarpReductions {
 public:
  // Looks at the definitions among `helper_defs` (indices into structure.functions).
  WarpReductions(const std::string& code_view, const Structure& structure,
                 const std::vector<int>& helper_defs);

  // The rewrite of a helper when every definition of its name is one template of one kind
  // (Shuffle: the helper is dropped).
  const WarpHelper* helper(const std::string& name) const;
  // The emitted body ('{' .. '}') of one rewritten definition, "" for others and for Shuffle.
  std::string body(int function_index) const;

  // Calls of the rewritten helpers and __ballot_sync in a kernel body.
  WarpKernelRewrite rewrite_kernel(const Function& kernel) const;

 private:
  const std::string& m_code;
  std::map<std::string, WarpHelper> m_helpers;
  std::map<int, std::string> m_bodies;
};

}  // namespace gc2cl
