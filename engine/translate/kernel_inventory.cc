#include "translate/kernel_inventory.h"

#include <algorithm>
#include <iterator>

#include "translate/code_search.h"

namespace gc2cl {
namespace {

// The name of the function declared after a `__global__` at `pos`: the identifier before the first
// '(' outside template brackets (qualifiers, return type and __launch_bounds__(...) skipped).
UnparsedKernel describe(const std::string& code, std::size_t pos) {
  UnparsedKernel k;
  k.offset = pos;
  std::size_t i = pos + 10;
  int angle = 0;
  std::string last_ident;
  while (i < code.size() && code[i] != ';' && code[i] != '{') {
    const char c = code[i];
    if (is_ident_char(c)) {
      std::size_t e = i;
      while (e < code.size() && is_ident_char(code[e])) ++e;
      last_ident = code.substr(i, e - i);
      i = e;
      continue;
    }
    if (c == '<') ++angle;
    if (c == '>' && angle > 0) --angle;
    if (c == '(' && angle == 0) {
      const std::size_t close = matching_bracket(code, i, code.size());
      if (close == std::string::npos) break;
      if (last_ident == "__launch_bounds__" || last_ident == "__attribute__") {
        i = close + 1;
        continue;
      }
      // A parenthesised name, `void (k)(...)`.
      const std::string inner = normalise_space(code.substr(i + 1, close - i - 1));
      const std::size_t next = skip_space(code, close + 1);
      if (!inner.empty() && next < code.size() && code[next] == '(' &&
          std::all_of(inner.begin(), inner.end(), is_ident_char)) {
        last_ident = inner;
        i = next;
        continue;
      }
      k.name = last_ident;
      std::size_t after = close + 1;
      while (after < code.size() && code[after] != ';' && code[after] != '{') ++after;
      k.is_definition = after < code.size() && code[after] == '{';
      return k;
    }
    ++i;
  }
  return k;
}

// Whether `at` lies in one of `spans` (sorted by begin, not overlapping): one binary search, so
// that an export of thousands of kernels is not checked pairwise.
bool covered(const std::vector<Span>& spans, std::size_t at) {
  auto it = std::upper_bound(spans.begin(), spans.end(), at,
                             [](std::size_t p, const Span& s) { return p < s.begin; });
  return it != spans.begin() && at < std::prev(it)->end;
}

std::vector<Span> sorted(std::vector<Span> spans) {
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.begin < b.begin; });
  return spans;
}

}  // namespace

std::vector<UnparsedKernel> unparsed_kernels(const std::string& code, const Structure& structure) {
  std::vector<Span> kernels;
  for (const Function& f : structure.functions)
    if (f.kind == FunctionKind::Global) kernels.push_back(f.decl);
  kernels = sorted(std::move(kernels));
  std::vector<UnparsedKernel> out;
  for (std::size_t hit : find_identifier(code, Span{0, code.size()}, "__global__"))
    if (!covered(kernels, hit)) out.push_back(describe(code, hit));
  return out;
}

std::vector<std::size_t> unparsed_launches(const std::string& code, const Structure& structure) {
  std::vector<Span> launches;
  for (const Launch& l : structure.launches) launches.push_back(l.statement);
  launches = sorted(std::move(launches));
  std::vector<std::size_t> out;
  for (std::size_t at = code.find("<<<"); at != std::string::npos; at = code.find("<<<", at + 3))
    if (!covered(launches, at)) out.push_back(at);
  return out;
}

std::vector<KernelRecord> kernels_not_translated(const SourceText& file, const std::string& relative_path,
                                                 const std::string& why) {
  std::vector<KernelRecord> out;
  if (file.code_view().find("__global__") == std::string::npos) return out;
  const Structure st = scan_structure(file);
  auto add = [&](const std::string& name, std::size_t offset, const std::string& reason) {
    KernelRecord r;
    r.name = r.cuda_name = name.empty() ? "(no name found)" : name;
    r.file = relative_path;
    r.line = file.line_col(offset).line;
    r.status = "unsupported";
    r.reason = reason;
    out.push_back(std::move(r));
  };
  for (const Function& f : st.functions)
    if (f.kind == FunctionKind::Global && f.is_definition)
      add(f.name, f.name_span.begin, "in " + relative_path + ": " + why);
  for (const UnparsedKernel& u : unparsed_kernels(file.code_view(), st))
    if (u.is_definition)
      add(u.name, u.offset, "in " + relative_path + ": " + why + "; kernel definition not understood");
  std::stable_sort(out.begin(), out.end(),
                   [](const KernelRecord& a, const KernelRecord& b) { return a.line < b.line; });
  return out;
}

}  // namespace gc2cl
