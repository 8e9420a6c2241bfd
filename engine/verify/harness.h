// The verify harness: one C++ main per entry point, compiled unchanged against the reference and
// against the translation. It reads the inputs (inputs.h) from argv[1], calls the entry point once
// and writes every output to argv[2] as (uint64 element count, raw elements) in the order of
// `harness_outputs`: the return value first, then in/out and output parameters in prototype order.
#pragma once
#include <string>
#include <vector>

#include "verify/entry_point.h"

namespace gc2cl {

struct HarnessOutput {
  std::string name;
  ElemType elem;
  int param = -1;  // -1 for the return value
};
std::vector<HarnessOutput> harness_outputs(const EntryPoint& entry);

// `project` is the export's <project>_initialize/_terminate stem ("" when it has none).
std::string make_harness(const EntryPoint& entry, const std::string& project, bool call_initialize);

}  // namespace gc2cl
