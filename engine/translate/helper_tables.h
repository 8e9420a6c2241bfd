// __constant__ tables filled at run time (cudaMemcpyToSymbol) and __device__ variables reach
// OpenCL code only as kernel arguments (symbol buffers: __constant, or __global for __device__). A __device__ helper that reads one gets it as an extra `__constant T *NAME` parameter,
// and so does every helper on a call path to it; each call passes NAME on, and a kernel that calls
// such a helper takes the table as an argument even when its own body does not name it.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "structure.h"

namespace gc2cl {

struct HelperTables {
  // helper name -> the tables (indices into structure.globals) it needs, in declaration order
  std::map<std::string, std::vector<int>> needed;
  std::set<int> writable;  // __device__ variables among them

  // ", __constant T *NAME" for each table of `helper` ("" when none)
  std::string extra_params(const Structure& structure, const std::string& helper) const;
  // (offset of each call's ')', ", NAME...") for the calls inside `within` of helpers that need tables
  std::vector<std::pair<std::size_t, std::string>> call_args(const std::string& code,
                                                             const Structure& structure,
                                                             Span within) const;
  // A symbol that is not an array is a pointer in OpenCL: NAME.m -> NAME->m, NAME -> (*NAME),
  // for the `symbols` used inside `within`.
  std::vector<std::pair<Span, std::string>> scalar_symbol_edits(const std::string& code,
                                                                const Structure& structure,
                                                                Span within,
                                                                const std::set<int>& symbols) const;
};

// `runtime_tables`: globals filled at run time; `uses`: function index -> helpers it calls,
// directly or not; `helper_defs`: the helper definitions.
HelperTables find_helper_tables(const std::string& code, const Structure& structure,
                                const std::vector<int>& runtime_tables,
                                const std::set<int>& writable,
                                const std::vector<int>& helper_defs,
                                const std::map<int, std::set<std::string>>& uses);

}  // namespace gc2cl
