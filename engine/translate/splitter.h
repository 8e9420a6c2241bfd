// The splitter behind split_cuda_tu (cuda_split.h), in three files: analysis and kernel planning
// (cuda_split.cc), the device document (split_device_document.cc) and the host document
// (split_host_document.cc). Internal to engine/translate.
#pragma once
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cuda_split.h"
#include "translate/address_space_clones.h"
#include "translate/device_types.h"
#include "translate/helper_tables.h"
#include "translate/kernel_plan.h"
#include "translate/warp_reduction.h"

namespace gc2cl {
namespace split_detail {

struct TextEdit {
  Span span;
  std::string text;
  std::string rule;
};

inline bool is_device_function(const Function& f) {
  return f.kind == FunctionKind::Device || f.kind == FunctionKind::HostDevice;
}

// `text` without the whole-word `token` (and the blanks after it).
std::string strip_token(std::string text, const std::string& token);

// The bytes [from, to) as pieces with `edits` (sorted by start) made: copies between them, the
// edits' text in their place. An edit that starts inside one already made is dropped (a launch
// inside a kernel, a __device__ symbol declared twice); empty copies are left out.
void append_edited(std::size_t from, std::size_t to, const std::vector<TextEdit>& edits,
                   std::vector<Piece>* out);

class Splitter {
 public:
  Splitter(const SourceText& source, const Structure& structure, const SplitOptions& options)
      : m_src(source),
        m_st(structure),
        m_opt(options),
        m_code(source.code_view()),
        m_bytes(source.bytes()),
        m_types(source, structure, options) {}

  SplitResult run();

 private:
  void diag(const char* code, Severity severity, std::size_t offset, const std::string& rule,
            const std::string& message, const std::string& hint = "");
  int line_of(std::size_t offset) const { return m_src.line_col(offset).line; }
  std::size_t doc_comment_begin(std::size_t decl_begin) const;
  void name_kernels();
  void classify_globals();
  bool shareable_symbol_type(const std::string& type) const;
  void build_call_graph();
  void check_helpers();
  void plan_kernels();
  void resolve_launches();
  void capability_warnings();
  std::string helper_signature(const Function& f, const HelperClone* clone = nullptr) const;
  std::string emitted_signature(const Function& f, const HelperClone* clone = nullptr) const;
  void emit_device();
  void emit_host();
  // Every __global__ and <<< the structure scan did not understand, reported (kernel_inventory.h).
  void account_for_unparsed();
  // `at`, or the line of the `extern "C" {` whose block holds `at` (nothing else open around it).
  std::size_t before_extern_c_block(std::size_t at) const;
  std::vector<Piece> kernel_body_pieces(std::size_t k);
  std::vector<Piece> helper_body_pieces(const Function& f, const std::vector<CallRename>& renames) const;

  const SourceText& m_src;
  const Structure& m_st;
  const SplitOptions& m_opt;
  const std::string& m_code;
  const std::string& m_bytes;
  DeviceTypes m_types;
  SplitResult m_result;

  std::vector<int> m_kernel_defs;            // function indices
  std::vector<int> m_helper_defs;
  std::map<int, std::string> m_cl_names;     // kernel def -> OpenCL name
  std::set<std::string> m_overloaded_helpers;
  std::set<std::string> m_helper_names;
  std::map<std::string, std::string> m_helper_unsupported;  // name -> reason
  std::vector<int> m_const_init;             // global indices: __constant__ with initialiser
  std::vector<int> m_const_runtime;          // __constant__ filled at run time, __device__ variables
  std::set<int> m_writable_symbols;          // ... of which __device__ (a __global symbol buffer)
  std::vector<int> m_device_globals;         // initialised __device__ / file-scope __shared__
  std::map<int, std::set<std::string>> m_uses;  // function index -> helpers used, transitively
  std::unique_ptr<WarpReductions> m_warp;     // GPU Coder's reduction helpers, rewritten
  HelperTables m_tables;                      // run-time __constant__ tables helpers read
  std::unique_ptr<AddressSpaceClones> m_clones;  // helpers called with non-global pointers
  std::vector<KernelPlan> m_plans;            // parallel to m_kernel_defs
  std::vector<KernelRecord> m_unparsed;       // kernels whose declaration was not understood
  std::map<std::string, int> m_unparsed_names;  // their names -> line
  std::vector<std::vector<TextEdit>> m_body_edits;  // parallel: edits inside the kernel body
  std::vector<std::string> m_hoisted;         // parallel: text inserted after the body's '{'
  std::map<int, int> m_launch_plan;           // launch index -> plan index
  std::vector<std::vector<int>> m_plan_launches;
};

}  // namespace split_detail
}  // namespace gc2cl
