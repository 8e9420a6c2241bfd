// __device__ helpers called with pointers that are not global memory. OpenCL C 1.2 pointers carry
// their address space in their type, and the split declares helper pointer parameters __global
// (GPU Coder mostly passes kernel buffers). A helper called on a __shared__ tile, a per-thread
// array, a scalar's address or a __constant__ table gets one clone per combination of address
// spaces its calls use (H_as_lp: first pointer __local, second __private), and each call is
// renamed. Calls inside helpers are followed from every kernel, so a clone that passes its own
// pointer on makes the callee's clone too.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "structure.h"

namespace gc2cl {

struct HelperClone {
  int function = -1;                // the helper definition (index into structure.functions)
  std::string name;                 // the clone's name in the .cl
  std::vector<std::string> spaces;  // per parameter: "__global" ... for pointers, "" otherwise
};

struct CallRename {
  std::size_t at = 0;               // offset of the called name
  std::size_t length = 0;
  std::string name;                 // the clone called there
};

class AddressSpaceClones {
 public:
  // `helpers`: the helper definitions that are emitted (not rewritten or reported); `overloaded`:
  // helper names with several definitions (not cloned: a call cannot be matched to one by name).
  AddressSpaceClones(const std::string& code_view, const Structure& structure,
                     const std::vector<int>& kernels, const std::vector<int>& helpers,
                     const std::set<std::string>& overloaded);

  const std::vector<HelperClone>& clones() const { return m_clones; }
  // The calls to rename inside a kernel, a helper as written (all pointers __global), or a clone.
  const std::vector<CallRename>& kernel_renames(int kernel) const { return lookup(m_kernel, kernel); }
  const std::vector<CallRename>& helper_renames(int helper) const { return lookup(m_helper, helper); }
  const std::vector<CallRename>& clone_renames(std::size_t clone) const { return m_clone_renames[clone]; }
  // Why a kernel cannot be translated ("" when it can): an overloaded helper given a pointer that
  // is not global memory.
  std::string kernel_problem(int kernel) const;

 private:
  struct Context {
    int function;
    std::vector<std::string> spaces;  // of the function's parameters (kernels: their own rules)
    bool is_kernel;
  };
  void walk(const Context& context, std::vector<CallRename>* renames, std::string* problem);
  std::string space_of(const Context& context, const std::string& argument, std::size_t call_at) const;
  static const std::vector<CallRename>& lookup(const std::map<int, std::vector<CallRename>>& m, int k);

  const std::string& m_code;
  const Structure& m_st;
  std::map<std::string, int> m_by_name;        // helper name -> its one definition
  std::set<std::string> m_overloaded;
  std::map<std::string, std::size_t> m_by_key;  // "fi:spaces" -> clone index
  std::set<std::string> m_taken;                // names in use
  std::vector<HelperClone> m_clones;
  std::vector<std::vector<CallRename>> m_clone_renames;
  std::map<int, std::vector<CallRename>> m_kernel, m_helper;
  std::map<int, std::string> m_kernel_problems;
};

}  // namespace gc2cl
