// The host document of a split: kernels, helpers and device globals removed, each launch replaced
// by a helper-runtime call (launch_call), the program reference and packed structs near the top.
#include <algorithm>

#include "translate/code_search.h"
#include "translate/launch_call.h"
#include "translate/splitter.h"

namespace gc2cl {
namespace split_detail {

std::size_t Splitter::before_extern_c_block(std::size_t at) const {
  std::size_t open = std::string::npos;
  int depth = 0;
  for (std::size_t i = 0; i < at && i < m_code.size(); ++i) {
    if (m_code[i] == '{' && depth++ == 0) open = i;
    if (m_code[i] == '}' && depth > 0) --depth;
  }
  if (depth != 1 || open == std::string::npos) return at;
  std::size_t head = m_bytes.rfind("extern", open);
  if (head == std::string::npos || m_bytes.find_first_not_of(" \t\r\n\"C", head + 6) != open)
    return at;
  while (head > 0 && m_bytes[head - 1] != '\n') --head;
  return head;
}

void Splitter::emit_host() {
  std::vector<TextEdit> edits;
  std::string base = m_opt.cl_file;
  // A prototype goes with its line and one blank line after it, when nothing else is on them.
  auto whole_lines = [&](Span span) {
    std::size_t b = span.begin;
    while (b > 0 && (m_bytes[b - 1] == ' ' || m_bytes[b - 1] == '\t')) --b;
    if (b > 0 && m_bytes[b - 1] != '\n') return span;
    std::size_t e = span.end;
    while (e < m_bytes.size() && (m_bytes[e] == ' ' || m_bytes[e] == '\t' || m_bytes[e] == '\r')) ++e;
    if (e < m_bytes.size() && m_bytes[e] != '\n') return span;
    if (e < m_bytes.size()) ++e;
    std::size_t blank = e;
    while (blank < m_bytes.size() && (m_bytes[blank] == ' ' || m_bytes[blank] == '\t' || m_bytes[blank] == '\r')) ++blank;
    if (blank < m_bytes.size() && m_bytes[blank] == '\n') e = blank + 1;
    return Span{b, e};
  };
  std::size_t first_removed = m_bytes.size();
  bool first_is_prototype = false;
  for (std::size_t i = 0; i < m_st.functions.size(); ++i) {
    const Function& f = m_st.functions[i];
    if (f.kind != FunctionKind::Global && f.kind != FunctionKind::Device) continue;
    if (!f.is_definition) {
      const Span gone = whole_lines(f.decl);
      edits.push_back(TextEdit{gone, "", "generator/host-document"});
      if (gone.begin < first_removed) {
        first_removed = gone.begin;
        first_is_prototype = true;
      }
      continue;
    }
    const Span span{doc_comment_begin(f.decl.begin), f.decl.end};
    std::string name = f.name;
    auto cl = m_cl_names.find(static_cast<int>(i));
    if (cl != m_cl_names.end()) name = cl->second;
    edits.push_back(TextEdit{span,
                         "/* gc2cl: " + std::string(f.kind == FunctionKind::Global ? "kernel " : "") +
                             name + " moved to " + base + " */",
                         "generator/host-document"});
    if (span.begin < first_removed) {
      first_removed = span.begin;
      first_is_prototype = false;
    }
  }
  for (const GlobalVar& g : m_st.globals) {
    // The host reaches the symbol by name (cudaMemcpyToSymbol("NAME", ...), symbol_address).
    edits.push_back(TextEdit{g.decl, "/* gc2cl: " + g.qualifier + " " + g.name + " moved to " + base +
                                     " */",
                         "generator/constant-memory"});
    if (g.decl.begin < first_removed) {
      first_removed = g.decl.begin;
      first_is_prototype = false;
    }
  }
  for (const auto& [li, k] : m_launch_plan) {
    const Launch& l = m_st.launches[static_cast<std::size_t>(li)];
    const int lines = count_newlines(m_bytes, l.statement) + 1;
    const KernelPlan& plan = m_plans[static_cast<std::size_t>(k)];
    const std::string indent = line_indent(m_bytes, l.statement.begin);
    const std::size_t col = static_cast<std::size_t>(m_src.line_col(l.statement.begin).col - 1);
    const std::string text = plan.record.status == "translated"
                                 ? launch_call_text(plan, l, indent + "    ", lines, col)
                                 : unsupported_launch_text(l, plan.cl_name, indent, lines, col);
    edits.push_back(TextEdit{l.statement, text, "generator/launch"});
  }
  // Nothing is inserted before a UTF-8 byte-order mark: it must stay the file's first bytes.
  const std::size_t text_start = m_bytes.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  // The program reference and packed structs: in place of the first prototype when it follows
  // the includes, else right after the last include.
  if (!m_kernel_defs.empty()) {
    std::string anchor = "static const gc2cl::ProgramRef gc2cl_program{\"" + base + "\", nullptr};";
    for (const KernelPlan& p : m_plans)
      if (p.packed && p.record.status == "translated") anchor += "\n" + packed_struct_cpp(p.layout);
    if (!anchor.empty() && anchor.back() == '\n') anchor.pop_back();
    std::size_t last_include_end = text_start;
    for (const Include& inc : m_st.includes)
      if (inc.span.begin < first_removed) last_include_end = std::max(last_include_end, inc.span.end);
    bool merged = false;
    // Only at file scope: a prototype inside `namespace coder { ... }` would hide the reference.
    int depth_at_first = 0;
    for (std::size_t i = 0; i < first_removed && i < m_code.size(); ++i) {
      if (m_code[i] == '{') ++depth_at_first;
      if (m_code[i] == '}') --depth_at_first;
    }
    if (first_is_prototype && first_removed >= last_include_end && depth_at_first == 0) {
      for (TextEdit& e : edits)
        if (e.span.begin == first_removed) {
          e.text = anchor + "\n\n";
          merged = true;
        }
    }
    if (!merged)
      edits.push_back(TextEdit{Span{last_include_end, last_include_end},
                           (last_include_end == text_start ? "" : "\n") + anchor +
                               (last_include_end == text_start ? "\n" : ""),
                           "generator/host-document"});
  }
  // nvcc includes cuda_runtime.h implicitly; the host file needs its replacement explicitly.
  bool has_runtime_include = false;
  for (const Include& inc : m_st.includes)
    if (inc.target == "cuda_runtime.h" || inc.target == "cuda.h" ||
        inc.target == "cuda_runtime_api.h" || inc.target == "opencl_helper.h")
      has_runtime_include = true;
  if (!has_runtime_include) {
    std::size_t at = m_st.includes.empty() ? text_start : m_st.includes.front().span.begin;
    // Simulink ERT wraps its includes in `extern "C" { ... }`: the C++ header goes before the block.
    at = before_extern_c_block(at);
    edits.insert(edits.begin(),
                 TextEdit{Span{at, at}, "#include \"opencl_helper.h\"\n", "generator/host-document"});
  }
  std::stable_sort(edits.begin(), edits.end(),
                   [](const TextEdit& a, const TextEdit& b) { return a.span.begin < b.span.begin; });
  append_edited(0, m_bytes.size(), edits, &m_result.host);
}

}  // namespace split_detail
}  // namespace gc2cl
