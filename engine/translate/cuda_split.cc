// split_cuda_tu: plans every kernel (kernel_plan), then writes the device document (types,
// constants, helpers, kernels in source order; split_device_document.cc) and the host document
// (device code removed, launches replaced by launch_call; split_host_document.cc).
#include "cuda_split.h"

#include <algorithm>
#include <cstdlib>

#include "translate/code_search.h"
#include "translate/half_storage.h"
#include "translate/coder_array_edits.h"
#include "translate/kernel_inventory.h"
#include "translate/local_pointers.h"
#include "translate/splitter.h"

namespace gc2cl {
namespace split_detail {

std::string strip_token(std::string text, const std::string& token) {
  std::size_t pos = 0;
  while ((pos = text.find(token, pos)) != std::string::npos) {
    const bool left = pos == 0 || !is_ident_char(text[pos - 1]);
    const bool right = pos + token.size() >= text.size() || !is_ident_char(text[pos + token.size()]);
    if (!left || !right) {
      pos += token.size();
      continue;
    }
    std::size_t end = pos + token.size();
    while (end < text.size() && (text[end] == ' ' || text[end] == '\t')) ++end;
    text.erase(pos, end - pos);
  }
  return text;
}

void append_edited(std::size_t from, std::size_t to, const std::vector<TextEdit>& edits,
                   std::vector<Piece>* out) {
  std::size_t pos = from;
  for (const TextEdit& e : edits) {
    if (e.span.begin < pos) continue;
    if (e.span.begin > pos) out->push_back(Piece::copy(Span{pos, e.span.begin}));
    out->push_back(Piece::generated(e.span, e.text, e.rule));
    pos = e.span.end;
  }
  if (pos < to) out->push_back(Piece::copy(Span{pos, to}));
}

void Splitter::diag(const char* code, Severity severity, std::size_t offset,
                    const std::string& rule, const std::string& message, const std::string& hint) {
  Diagnostic d;
  d.code = code;
  d.severity = severity;
  d.file = m_opt.relative_path;
  const LineCol lc = m_src.line_col(std::min(offset, m_src.size() ? m_src.size() - 1 : 0));
  d.line = lc.line;
  d.col = lc.col;
  d.rule = rule;
  d.message = message;
  d.hint = hint;
  m_result.diagnostics.push_back(d);
}

// Start of the comment block directly above a definition (no blank line in between).
std::size_t Splitter::doc_comment_begin(std::size_t decl_begin) const {
  std::size_t begin = decl_begin;
  std::size_t pos = decl_begin;
  for (;;) {
    std::size_t p = pos;
    int newlines = 0;
    while (p > 0 && (m_bytes[p - 1] == ' ' || m_bytes[p - 1] == '\t' || m_bytes[p - 1] == '\n' ||
                     m_bytes[p - 1] == '\r')) {
      if (m_bytes[p - 1] == '\n') ++newlines;
      --p;
    }
    if (p == 0 || newlines > 1) break;
    const ByteKind k = m_src.kind(p - 1);
    if (k != ByteKind::LineComment && k != ByteKind::BlockComment) break;
    while (p > 0 && m_src.kind(p - 1) == k) --p;
    // A line comment run stops at the start of its line; keep only whole-line comments.
    std::size_t line_start = p;
    while (line_start > 0 && (m_bytes[line_start - 1] == ' ' || m_bytes[line_start - 1] == '\t'))
      --line_start;
    if (line_start > 0 && m_bytes[line_start - 1] != '\n') break;
    begin = line_start;
    pos = line_start;
  }
  return begin;
}

void Splitter::name_kernels() {
  std::set<std::string> taken;
  for (const Function& f : m_st.functions) taken.insert(f.name);
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < m_st.functions.size(); ++i) {
    const Function& f = m_st.functions[i];
    if (f.kind == FunctionKind::Global && f.is_definition) {
      m_kernel_defs.push_back(static_cast<int>(i));
      int& n = seen[f.name];
      std::string name = f.name;
      if (n > 0) {
        int suffix = n;
        do {
          name = f.name + "_" + std::to_string(suffix++);
        } while (taken.count(name) != 0);
        taken.insert(name);
      }
      ++n;
      m_cl_names[static_cast<int>(i)] = name;
    } else if (is_device_function(f)) {
      m_helper_names.insert(f.name);
      if (f.is_definition) m_helper_defs.push_back(static_cast<int>(i));
    }
  }
  std::map<std::string, int> helper_count;
  for (int i : m_helper_defs) ++helper_count[m_st.functions[static_cast<std::size_t>(i)].name];
  for (const auto& [name, count] : helper_count)
    if (count > 1) m_overloaded_helpers.insert(name);
}

// A __device__ variable becomes a __global symbol buffer the host fills byte for byte: its type
// must have one layout on both sides.
bool Splitter::shareable_symbol_type(const std::string& type) const {
  const ScalarType scalar = classify_scalar(type);
  if (scalar.cls != ScalarClass::NotScalar) return scalar.cls != ScalarClass::Bool;
  std::string name = type;
  const std::size_t colons = name.rfind("::");
  if (colons != std::string::npos) name = name.substr(colons + 2);
  return m_types.struct_size(name) > 0 && !m_types.struct_has_pointers(name) &&
         !m_types.struct_has_bool(name);
}

void Splitter::classify_globals() {
  for (std::size_t i = 0; i < m_st.globals.size(); ++i) {
    const GlobalVar& g = m_st.globals[i];
    const std::string decl = m_code.substr(g.decl.begin, g.decl.size());
    if (g.qualifier == "__constant__") {
      if (decl.find('=') != std::string::npos)
        m_const_init.push_back(static_cast<int>(i));
      else
        m_const_runtime.push_back(static_cast<int>(i));
    } else if (g.qualifier == "__device__" && decl.find('=') == std::string::npos &&
               shareable_symbol_type(g.type)) {
      // A symbol buffer like a run-time __constant__ table, read-write (cudaMemcpyTo/FromSymbol).
      m_const_runtime.push_back(static_cast<int>(i));
      m_writable_symbols.insert(static_cast<int>(i));
    } else {
      m_device_globals.push_back(static_cast<int>(i));
      diag("GC2CL-W204", Severity::Warning, g.decl.begin, "generator/device-globals",
           "file-scope " + g.qualifier + " variable '" + g.name +
               (g.qualifier != "__device__"
                    ? "' has no OpenCL C 1.2 equivalent (program-scope variables must be __constant)"
                    : decl.find('=') != std::string::npos
                          ? "' has an initialiser, which a symbol buffer made at run time cannot keep"
                          : "' has type " + g.type +
                                ", whose layout gc2cl cannot reproduce in OpenCL memory (an "
                                "unknown member type, a pointer or a bool)"),
           "kernels that use it are reported as not translated");
    }
  }
}

void Splitter::build_call_graph() {
  std::map<int, std::set<std::string>> direct;
  std::vector<int> all = m_helper_defs;
  all.insert(all.end(), m_kernel_defs.begin(), m_kernel_defs.end());
  for (int fi : all) {
    const Function& f = m_st.functions[static_cast<std::size_t>(fi)];
    for (const std::string& h : m_helper_names)
      if (calls_function(m_code, f.body, h)) direct[fi].insert(h);
  }
  for (int fi : all) {
    std::set<std::string> seen;
    std::vector<std::string> stack(direct[fi].begin(), direct[fi].end());
    while (!stack.empty()) {
      const std::string h = stack.back();
      stack.pop_back();
      if (!seen.insert(h).second) continue;
      for (int hj : m_helper_defs)
        if (m_st.functions[static_cast<std::size_t>(hj)].name == h)
          for (const std::string& next : direct[hj]) stack.push_back(next);
    }
    m_uses[fi] = seen;
  }
}

void Splitter::check_helpers() {
  for (int hi : m_helper_defs) {
    const Function& f = m_st.functions[static_cast<std::size_t>(hi)];
    std::string reason;
    for (const Param& p : f.params)
      if (p.is_reference) reason = "parameter '" + p.name + "' is a C++ reference";
    const WarpHelper* warp = m_warp->helper(f.name);
    if (warp == nullptr && !find_identifier(m_code, f.body, "__shared__").empty())
      reason = "declares __shared__ memory, which OpenCL allows only at kernel function scope";
    for (const std::string& h : m_uses[hi]) {
      const WarpHelper* used = m_warp->helper(h);
      if (warp == nullptr && used != nullptr && calls_function(m_code, f.body, h))
        reason = "calls GPU Coder's warp helper '" + h +
                 "', whose __local scratch only a kernel can declare";
    }
    for (int gi : m_device_globals) {
      const GlobalVar& g = m_st.globals[static_cast<std::size_t>(gi)];
      if (!find_identifier(m_code, f.body, g.name).empty())
        reason = "uses file-scope " + g.qualifier + " variable '" + g.name + "'";
    }
    if (!reason.empty() && m_helper_unsupported.count(f.name) == 0) {
      m_helper_unsupported[f.name] = reason;
      diag("GC2CL-W207", Severity::Warning, f.name_span.begin, "generator/device-helpers",
           "__device__ helper '" + f.name + "' is not translated: " + reason,
           "kernels calling it are reported as not translated");
    }
  }
  // A helper calling an untranslated helper is untranslated too.
  bool changed = true;
  while (changed) {
    changed = false;
    for (int hi : m_helper_defs) {
      const Function& f = m_st.functions[static_cast<std::size_t>(hi)];
      if (m_helper_unsupported.count(f.name) != 0) continue;
      for (const std::string& h : m_uses[hi])
        if (m_helper_unsupported.count(h) != 0) {
          m_helper_unsupported[f.name] = "calls '" + h + "', which is not translated";
          changed = true;
          break;
        }
    }
  }
}

void Splitter::plan_kernels() {
  for (int fi : m_kernel_defs) {
    const Function& f = m_st.functions[static_cast<std::size_t>(fi)];
    // The tables the kernel reads, and those the helpers it calls read (passed on to them).
    std::set<int> table_set;
    for (int gi : m_const_runtime)
      if (!find_identifier(m_code, f.body, m_st.globals[static_cast<std::size_t>(gi)].name).empty())
        table_set.insert(gi);
    for (const std::string& h : m_uses[fi]) {
      auto t = m_tables.needed.find(h);
      if (t != m_tables.needed.end()) table_set.insert(t->second.begin(), t->second.end());
    }
    std::vector<ConstantTableUse> tables;
    for (int gi : table_set) {
      const GlobalVar& g = m_st.globals[static_cast<std::size_t>(gi)];
      tables.push_back(ConstantTableUse{g.name, g.type, g.array_extent,
                                        m_writable_symbols.count(gi) != 0});
    }
    KernelPlan plan = plan_kernel(f, fi, m_cl_names[fi], tables, m_types, m_opt,
                                  line_of(f.decl.begin));
    std::vector<TextEdit> edits;
    std::string hoisted;
    // emxArray by value: only NAME.data crosses the boundary, as NAME_data.
    for (const std::string& emx : plan.emx_names) {
      for (std::size_t hit : find_identifier(m_code, f.body, emx)) {
        std::size_t p = skip_space(m_code, hit + emx.size());
        bool ok = p < m_code.size() && m_code[p] == '.';
        std::size_t member_end = p;
        if (ok) {
          std::size_t m = skip_space(m_code, p + 1);
          member_end = m;
          while (member_end < m_code.size() && is_ident_char(m_code[member_end])) ++member_end;
          ok = m_code.compare(m, member_end - m, "data") == 0 && member_end - m == 4;
        }
        if (!ok) {
          plan.unsupported.push_back("emxArray '" + emx +
                                     "' is used other than through " + emx +
                                     ".data (its size pointer is host memory)");
          break;
        }
        edits.push_back(TextEdit{Span{hit, member_end}, emx + "_data", "generator/emx-flatten"});
      }
    }
    // coder::gpu_array by value (R2023b+): NAME[i], NAME.size(k), NAME.data(), NAME.numel().
    for (const CoderArrayParam& a : plan.coder_arrays) {
      const std::string problem = coder_array_edits(m_code, f.body, a, &edits);
      if (!problem.empty()) plan.unsupported.push_back(problem);
    }
    // A device-resident emxArray (R2019b): NAME->data and NAME->size become the two buffers.
    for (const std::string& emx : plan.resident_emx_names) {
      for (std::size_t hit : find_identifier(m_code, f.body, emx)) {
        const std::size_t p = skip_space(m_code, hit + emx.size());
        std::size_t member_end = p;
        std::string member;
        if (m_code.compare(p, 2, "->") == 0) {
          const std::size_t m = skip_space(m_code, p + 2);
          member_end = m;
          while (member_end < m_code.size() && is_ident_char(m_code[member_end])) ++member_end;
          member = m_code.substr(m, member_end - m);
        }
        if (member != "data" && member != "size") {
          plan.unsupported.push_back("device-resident emxArray '" + emx + "' is used other than through " +
                                     emx + "->data and " + emx + "->size");
          break;
        }
        edits.push_back(TextEdit{Span{hit, member_end}, emx + "_" + member, "generator/emx-flatten"});
      }
    }
    // __shared__ declared in a nested block: hoist to kernel scope, as OpenCL requires.
    std::set<std::string> shared_names;
    for (std::size_t hit : find_identifier(m_code, f.body, "__shared__")) {
      int depth = 0;
      for (std::size_t i = f.body.begin; i < hit; ++i) {
        if (m_code[i] == '{') ++depth;
        if (m_code[i] == '}') --depth;
      }
      const std::size_t semi = m_code.find(';', hit);
      if (semi == std::string::npos || semi >= f.body.end) continue;
      std::set<std::string> ids;
      // The declared name: last identifier before '[' or ';'.
      std::string decl = m_code.substr(hit, semi - hit);
      const std::size_t bracket = decl.find('[');
      std::string head = decl.substr(0, bracket);
      std::size_t e = head.find_last_not_of(" \t\n");
      std::size_t b = e;
      while (b != std::string::npos && b > 0 && is_ident_char(head[b - 1])) --b;
      const std::string name = e == std::string::npos ? "" : head.substr(b, e - b + 1);
      if (!shared_names.insert(name).second) {
        plan.unsupported.push_back("two __shared__ arrays named '" + name +
                                   "' in nested blocks cannot both be hoisted to kernel scope");
        continue;
      }
      if (depth > 1) {
        hoisted += "\n  " + m_bytes.substr(hit, semi + 1 - hit);
        edits.push_back(TextEdit{Span{hit, semi + 1}, "", "generator/shared-hoist"});
      }
    }
    // Pointer locals into the __shared__ tiles, and the casts on them, stay __local.
    for (const LocalPointerEdit& e : local_pointer_edits(m_code, f.body, shared_names))
      edits.push_back(TextEdit{e.span, e.text, "generator/local-pointers"});
    // Half precision as storage: loads, rounding stores, float locals.
    if (!plan.half_buffers.empty() || !plan.half_emx.empty() ||
        !find_identifier(m_code, f.body, "__half").empty()) {
      const HalfRewrite half = rewrite_half_storage(m_code, f.body, plan.half_buffers, plan.half_emx);
      for (const HalfEdit& e : half.edits)
        edits.push_back(TextEdit{e.span, e.text, "generator/half-storage"});
      if (!half.unsupported.empty()) plan.unsupported.push_back(half.unsupported);
    }
    for (const CallRename& r : m_clones->kernel_renames(fi))
      edits.push_back(TextEdit{Span{r.at, r.at + r.length}, r.name, "generator/address-space-clones"});
    if (!m_clones->kernel_problem(fi).empty()) plan.unsupported.push_back(m_clones->kernel_problem(fi));
    for (const auto& [span, text] : m_tables.scalar_symbol_edits(m_code, m_st, f.body, table_set))
      edits.push_back(TextEdit{span, text, "generator/constant-memory"});
    for (const auto& [close, args] : m_tables.call_args(m_code, m_st, f.body))
      edits.push_back(TextEdit{Span{close, close}, args, "generator/constant-memory"});
    // GPU Coder's warp reductions: __local scratch at kernel scope, passed to each call.
    const WarpKernelRewrite warp = m_warp->rewrite_kernel(f);
    for (const WarpKernelRewrite::Edit& e : warp.edits)
      edits.push_back(TextEdit{e.span, e.text, "generator/warp-reduction"});
    hoisted += warp.hoisted;
    if (!warp.unsupported.empty()) plan.unsupported.push_back(warp.unsupported);
    for (int gi : m_device_globals) {
      const GlobalVar& g = m_st.globals[static_cast<std::size_t>(gi)];
      if (!find_identifier(m_code, f.body, g.name).empty())
        plan.unsupported.push_back("uses file-scope " + g.qualifier + " variable '" + g.name + "'");
    }
    for (const std::string& h : m_uses[fi]) {
      auto it = m_helper_unsupported.find(h);
      if (it != m_helper_unsupported.end())
        plan.unsupported.push_back("calls __device__ helper '" + h + "', which is not translated: " +
                                   it->second);
    }
    for (const Launch& l : m_st.launches)
      if (l.enclosing_function == fi)
        plan.unsupported.push_back("launches kernel '" + l.kernel +
                                   "' from device code (dynamic parallelism)");
    const auto late = m_opt.not_translated.find(m_cl_names[fi]);
    if (late != m_opt.not_translated.end()) plan.unsupported.push_back(late->second);
    if (!plan.unsupported.empty()) {
      plan.record.status = "unsupported";
      plan.record.reason = plan.unsupported.front();
      plan.record.cl_file.clear();
      diag("GC2CL-W201", Severity::Warning, f.name_span.begin, "generator/kernel-signature",
           "kernel '" + f.name + "' is not translated: " + plan.record.reason,
           plan.unsupported.size() > 1
               ? std::to_string(plan.unsupported.size() - 1) + " more reason(s) in the report"
               : "");
    }
    // Insertions before a replacement at the same offset; insertions among themselves as made.
    std::stable_sort(edits.begin(), edits.end(), [](const TextEdit& a, const TextEdit& b) {
      if (a.span.begin != b.span.begin) return a.span.begin < b.span.begin;
      return a.span.size() == 0 && b.span.size() != 0;
    });
    m_plans.push_back(plan);
    m_body_edits.push_back(edits);
    m_hoisted.push_back(hoisted);
  }
  m_plan_launches.resize(m_plans.size());
}

void Splitter::account_for_unparsed() {
  std::set<std::string> defined;
  for (const KernelPlan& p : m_plans) defined.insert(p.cuda_name);
  std::vector<UnparsedKernel> unparsed = unparsed_kernels(m_code, m_st);
  // A definition speaks for its prototypes; a prototype alone is reported where it stands.
  std::stable_sort(unparsed.begin(), unparsed.end(), [](const UnparsedKernel& a, const UnparsedKernel& b) {
    return a.is_definition > b.is_definition;
  });
  for (const UnparsedKernel& u : unparsed) {
    if (defined.count(u.name) != 0 || m_unparsed_names.count(u.name) != 0) continue;
    const std::string shown = u.name.empty() ? "(no name found)" : u.name;
    KernelRecord r;
    r.name = r.cuda_name = shown;
    r.file = m_opt.relative_path;
    r.line = line_of(u.offset);
    r.status = "unsupported";
    r.reason = "kernel definition not understood: gc2cl could not parse this __global__ " +
               std::string(u.is_definition ? "definition" : "declaration");
    diag("GC2CL-E205", Severity::Error, u.offset, "generator/kernel-definitions",
         "kernel '" + shown + "': " + r.reason,
         "the kernel is left out of the .cl; reduce the declaration to GPU Coder's form or file an issue");
    m_unparsed_names[u.name] = r.line;
    m_unparsed.push_back(std::move(r));
  }
  for (std::size_t at : unparsed_launches(m_code, m_st))
    diag("GC2CL-E206", Severity::Error, at, "generator/launch",
         "kernel launch '<<<' not understood: gc2cl could not find its kernel name, configuration "
         "or arguments", "the launch is left as it is");
}

void Splitter::resolve_launches() {
  for (std::size_t li = 0; li < m_st.launches.size(); ++li) {
    const Launch& l = m_st.launches[li];
    if (l.enclosing_function >= 0 &&
        m_st.functions[static_cast<std::size_t>(l.enclosing_function)].kind != FunctionKind::Host)
      continue;  // reported with the kernel/helper that contains it
    std::vector<std::size_t> candidates;
    for (std::size_t k = 0; k < m_plans.size(); ++k)
      if (m_plans[k].cuda_name == l.kernel) candidates.push_back(k);
    if (candidates.empty() && m_unparsed_names.count(l.kernel) != 0) {
      diag("GC2CL-E201", Severity::Error, l.name_span.begin, "generator/launch",
           "launch of '" + l.kernel + "', whose definition gc2cl did not understand (line " +
               std::to_string(m_unparsed_names.at(l.kernel)) + ")",
           "the kernel is reported unsupported; its launch is left as it is");
      continue;
    }
    if (candidates.empty()) {
      diag("GC2CL-E201", Severity::Error, l.name_span.begin, "generator/launch",
           "launch of '" + l.kernel + "', which is not defined in this translation unit",
           "kernels must be defined in the .cu that launches them (no relocatable device code)");
      continue;
    }
    if (candidates.size() > 1) {
      std::vector<std::size_t> by_count;
      for (std::size_t k : candidates)
        if (m_plans[k].cuda_param_count == static_cast<int>(l.args.size())) by_count.push_back(k);
      if (by_count.size() != 1) {
        diag("GC2CL-E202", Severity::Error, l.name_span.begin, "generator/launch",
             "cannot tell which overload of '" + l.kernel + "' this launch calls",
             "overloads are told apart by their number of parameters only");
        continue;
      }
      candidates = by_count;
    }
    const std::size_t k = candidates.front();
    if (m_plans[k].cuda_param_count != static_cast<int>(l.args.size())) {
      diag("GC2CL-E203", Severity::Error, l.name_span.begin, "generator/launch",
           "launch of '" + l.kernel + "' passes " + std::to_string(l.args.size()) +
               " arguments; the kernel takes " + std::to_string(m_plans[k].cuda_param_count));
      continue;
    }
    if (l.config.size() < 2 || l.config.size() > 4) {
      diag("GC2CL-E204", Severity::Error, l.name_span.begin, "generator/launch",
           "launch configuration must be <<<grid, block>>>");
      continue;
    }
    if (l.config.size() >= 3) {
      const std::string shmem = literal_block(l.config[2]);
      if (shmem != "0, 1, 1") {
        diag("GC2CL-W206", Severity::Warning, l.config_spans[2].begin, "generator/launch",
             "dynamic shared memory size '" + l.config[2] + "' is not translated",
             "GPU Coder never emits it; declare the __shared__ array with a fixed size");
        m_plans[k].unsupported.push_back("launched with dynamic shared memory");
      }
    }
    // A stream (config[3]) needs nothing: every stream is the runtime's one in-order queue.
    m_launch_plan[static_cast<int>(li)] = static_cast<int>(k);
    m_plan_launches[k].push_back(static_cast<int>(li));
  }
  for (std::size_t k = 0; k < m_plans.size(); ++k) {
    KernelPlan& plan = m_plans[k];
    if (!plan.unsupported.empty() && plan.record.status != "unsupported") {
      plan.record.status = "unsupported";
      plan.record.reason = plan.unsupported.front();
      plan.record.cl_file.clear();
    }
    if (m_plan_launches[k].empty()) continue;
    std::string common;
    bool all_literal = true;
    for (int li : m_plan_launches[k]) {
      const std::string b = literal_block(m_st.launches[static_cast<std::size_t>(li)].config[1]);
      if (b.empty() || (!common.empty() && b != common)) {
        all_literal = false;
        break;
      }
      common = b;
    }
    if (all_literal) plan.reqd_work_group_size = common;
  }
  // Each call of a kernel that is not translated is reported where it is, so that a reviewer sees
  // which host code paths cannot run.
  for (const auto& [li, k] : m_launch_plan) {
    const KernelPlan& plan = m_plans[static_cast<std::size_t>(k)];
    if (plan.record.status == "translated") continue;
    diag("GC2CL-W208", Severity::Warning, m_st.launches[static_cast<std::size_t>(li)].name_span.begin,
         "generator/launch",
         "launch of kernel '" + plan.cl_name + "', which is not translated: " + plan.record.reason,
         "the call is kept as a stub; at run time it sets cudaErrorInvalidDeviceFunction (cudaGetLastError)");
  }
}

void Splitter::capability_warnings() {
  const TargetProfile& t = m_opt.target;
  if (t.max_work_group_size > 0) {
    for (std::size_t k = 0; k < m_plans.size(); ++k) {
      for (int li : m_plan_launches[k]) {
        const std::string b = literal_block(m_st.launches[static_cast<std::size_t>(li)].config[1]);
        if (b.empty()) continue;
        long product = 1;
        std::size_t start = 0;
        for (int d = 0; d < 3; ++d) {
          product *= std::atol(b.c_str() + start);
          start = b.find(',', start) == std::string::npos ? b.size() : b.find(',', start) + 2;
        }
        if (product > t.max_work_group_size)
          diag("GC2CL-W403", Severity::Warning,
               m_st.launches[static_cast<std::size_t>(li)].config_spans[1].begin,
               "generator/target-capabilities",
               "launch of '" + m_plans[k].cl_name + "' uses " + std::to_string(product) +
                   " work-items per group; the " + t.name + " target allows " +
                   std::to_string(t.max_work_group_size),
               "the launch fails at run time with cudaErrorInvalidConfiguration");
      }
    }
  }
  if (t.fp64 && t.int64) return;
  static const char* k_fp64[] = {"double", "real_T", "real64_T", "creal_T", "creal64_T"};
  static const char* k_int64[] = {"int64_T", "uint64_T", "long", "size_t", "int64_t", "uint64_t",
                                  "mwGetGlobalThreadIndex", "mwGetTotalThreadsLaunched"};
  for (std::size_t k = 0; k < m_plans.size(); ++k) {
    if (m_plans[k].record.status != "translated") continue;
    const int fi = m_kernel_defs[k];
    const Function& f = m_st.functions[static_cast<std::size_t>(fi)];
    std::vector<Span> spans{f.decl};
    for (int hi : m_helper_defs)
      if (m_uses[fi].count(m_st.functions[static_cast<std::size_t>(hi)].name) != 0)
        spans.push_back(m_st.functions[static_cast<std::size_t>(hi)].decl);
    auto uses_any = [&](const char* const* words, std::size_t n) -> std::string {
      for (const Span& s : spans)
        for (std::size_t i = 0; i < n; ++i)
          if (!find_identifier(m_code, s, words[i]).empty()) return words[i];
      return "";
    };
    if (!t.fp64) {
      const std::string w = uses_any(k_fp64, sizeof k_fp64 / sizeof *k_fp64);
      if (!w.empty())
        diag("GC2CL-W401", Severity::Warning, f.name_span.begin, "generator/target-capabilities",
             "kernel '" + m_plans[k].cl_name + "' uses double precision ('" + w + "'), which the " +
                 t.name + " target provides only with cl_khr_fp64",
             "check the device's extensions, or generate single precision from the model");
    }
    if (!t.int64) {
      const std::string w = uses_any(k_int64, sizeof k_int64 / sizeof *k_int64);
      if (!w.empty())
        diag("GC2CL-W402", Severity::Warning, f.name_span.begin, "generator/target-capabilities",
             "kernel '" + m_plans[k].cl_name + "' uses 64-bit integers ('" + w + "'), which the " +
                 t.name + " target provides only with cles_khr_int64",
             "check the device's extensions");
    }
  }
}

SplitResult Splitter::run() {
  for (const Diagnostic& d : m_st.problems) m_result.diagnostics.push_back(d);
  name_kernels();
  m_warp = std::make_unique<WarpReductions>(m_code, m_st, m_helper_defs);
  classify_globals();
  build_call_graph();
  m_tables = find_helper_tables(m_code, m_st, m_const_runtime, m_writable_symbols, m_helper_defs,
                                m_uses);
  check_helpers();
  std::vector<int> emitted_helpers;
  for (int hi : m_helper_defs) {
    const std::string& name = m_st.functions[static_cast<std::size_t>(hi)].name;
    if (m_helper_unsupported.count(name) == 0 && m_warp->helper(name) == nullptr)
      emitted_helpers.push_back(hi);
  }
  m_clones = std::make_unique<AddressSpaceClones>(m_code, m_st, m_kernel_defs, emitted_helpers,
                                                  m_overloaded_helpers);
  plan_kernels();
  account_for_unparsed();
  resolve_launches();
  capability_warnings();
  emit_device();
  emit_host();
  for (const KernelPlan& p : m_plans) m_result.kernels.push_back(p.record);
  for (const KernelRecord& r : m_unparsed) m_result.kernels.push_back(r);
  for (const Launch& l : m_st.launches) {
    if (l.enclosing_function < 0) continue;
    const Function& f = m_st.functions[static_cast<std::size_t>(l.enclosing_function)];
    if (f.kind == FunctionKind::Host) continue;
    diag("GC2CL-W202", Severity::Warning, l.name_span.begin, "generator/launch",
         "kernel launch inside device function '" + f.name +
             "' (dynamic parallelism) has no OpenCL 1.2 equivalent");
  }
  std::stable_sort(m_result.diagnostics.begin(), m_result.diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return a.line != b.line ? a.line < b.line : a.col < b.col;
                   });
  return m_result;
}

}  // namespace split_detail

using split_detail::Splitter;

SplitResult split_cuda_tu(const SourceText& source, const Structure& structure,
                          const SplitOptions& options) {
  Splitter splitter(source, structure, options);
  return splitter.run();
}

}  // namespace gc2cl
