// Nothing vanishes: every `__global__` and every `<<<` in a TU's code is matched against what the
// structure scan parsed. A kernel whose declaration it did not understand, or a launch it did not
// recognise, is listed here, so that the split reports it (an unsupported kernel record and an
// error at file:line) instead of leaving it out of the .cl and the report alike.
#pragma once
#include <string>
#include <vector>

#include "cuda_split.h"
#include "source_text.h"
#include "structure.h"

namespace gc2cl {

struct UnparsedKernel {
  std::size_t offset = 0;   // the `__global__` token
  std::string name;         // the identifier before the parameter list, "" when none is found
  bool is_definition = false;
};

// `__global__` tokens of `code` (the code view: comments, strings, preprocessor lines blanked)
// that lie in no parsed __global__ function's declaration.
std::vector<UnparsedKernel> unparsed_kernels(const std::string& code, const Structure& structure);

// Offsets of `<<<` tokens that belong to no parsed launch.
std::vector<std::size_t> unparsed_launches(const std::string& code, const Structure& structure);

// The kernels a file gc2cl does not translate defines (a MathWorks runtime file, a header): one
// unsupported record each, the reason "in FILE: `why`", so that the report accounts for them.
std::vector<KernelRecord> kernels_not_translated(const SourceText& file, const std::string& relative_path,
                                                 const std::string& why);

}  // namespace gc2cl
