// Pointers into __shared__ memory. GPU Coder's tiled kernels keep pointer locals into their
// __shared__ tiles (`real32_T *aPtr; aPtr = (real32_T *)tileA; regA = *(float4 *)&aPtr[i];`). The
// address-space rules give every other device pointer __global, which OpenCL rejects for these, so
// the address space follows the pointer here: a pointer local assigned from a __shared__ array
// (directly, through casts or &S[i], or from another such pointer) is declared __local, and the
// casts applied to such pointers and arrays cast to __local.
#pragma once
#include <set>
#include <string>
#include <vector>

#include "span.h"

namespace gc2cl {

struct LocalPointerEdit {
  Span span;         // an insertion point (empty span)
  std::string text;  // "__local "
};

// Edits for the pointer locals and casts in `body` (a function body in the code view) that point
// into the __shared__ arrays named `shared_arrays`.
std::vector<LocalPointerEdit> local_pointer_edits(const std::string& code, Span body,
                                                  const std::set<std::string>& shared_arrays);

}  // namespace gc2cl
