// Lowering a coder::gpu_array / coder::array kernel parameter's uses in the kernel body (R2023b+
// dynamic arrays; kernel_plan.h gives the parameter NAME_data plus N sizes NAME_sizek).
#pragma once
#include <string>
#include <vector>

#include "translate/kernel_plan.h"
#include "translate/splitter.h"

namespace gc2cl {
namespace split_detail {

// The edits for `a`'s uses in `body`: NAME[i] -> NAME_data[i], NAME.size(k) -> NAME_sizek (k a
// literal), NAME.data() -> NAME_data, NAME.numel() -> the product of the sizes. Returns why it
// cannot be lowered (another member, a size of a computed dimension), or "".
std::string coder_array_edits(const std::string& code, Span body, const CoderArrayParam& a,
                              std::vector<TextEdit>* edits);

}  // namespace split_detail
}  // namespace gc2cl
