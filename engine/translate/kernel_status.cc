#include "translate/kernel_status.h"

#include <algorithm>
#include <map>
#include <set>

#include "source_text.h"
#include "translate/code_search.h"

namespace gc2cl {

std::vector<FoundFunction> find_definitions(const std::string& text) {
  SourceText src("", text);
  const std::string& code = src.code_view();
  std::vector<FoundFunction> out;
  int depth = 0;
  std::size_t last_boundary = 0;  // after the previous top-level ';' or '}'
  for (std::size_t i = 0; i < code.size(); ++i) {
    const char c = code[i];
    if (c == '{') {
      ++depth;
    } else if (c == '}') {
      if (depth > 0) --depth;
      if (depth == 0) last_boundary = i + 1;
    } else if (c == ';' && depth == 0) {
      last_boundary = i + 1;
    } else if (c == '(' && depth == 0) {
      // identifier before '('
      std::size_t e = i;
      while (e > 0 && (code[e - 1] == ' ' || code[e - 1] == '\t' || code[e - 1] == '\n')) --e;
      std::size_t b = e;
      while (b > 0 && is_ident_char(code[b - 1])) --b;
      if (b == e) continue;
      // matching ')'
      int pd = 0;
      std::size_t j = i;
      for (; j < code.size(); ++j) {
        if (code[j] == '(') ++pd;
        if (code[j] == ')' && --pd == 0) break;
      }
      if (j >= code.size()) break;
      std::size_t k = skip_space(code, j + 1);
      if (k >= code.size() || code[k] != '{') continue;  // prototype, attribute, ...
      if (code.compare(b, e - b, "__attribute__") == 0) continue;
      int bd = 0;
      std::size_t m = k;
      for (; m < code.size(); ++m) {
        if (code[m] == '{') ++bd;
        if (code[m] == '}' && --bd == 0) break;
      }
      if (m >= code.size()) break;
      FoundFunction f;
      f.name = code.substr(b, e - b);
      f.decl_begin = skip_space(code, last_boundary);
      f.body_end = m + 1;
      out.push_back(f);
      i = m;
      last_boundary = m + 1;
    }
  }
  return out;
}

int line_at(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(
                                                                        std::min(offset, text.size())),
                                         '\n'));
}

bool means_untranslated(const Diagnostic& d) {
  if (d.severity == Severity::Note) return false;
  if (d.code.compare(0, 7, "GC2CL-E") == 0) return true;
  return d.code.compare(0, 8, "GC2CL-W2") == 0 || d.code.compare(0, 8, "GC2CL-W3") == 0;
}

std::string omit_device_functions(const std::string& cl_text, const std::vector<std::string>& names,
                                  const std::string& reason) {
  const std::set<std::string> wanted(names.begin(), names.end());
  std::string out;
  std::size_t pos = 0;
  for (const FoundFunction& f : find_definitions(cl_text)) {
    if (wanted.count(f.name) == 0) continue;
    out += cl_text.substr(pos, f.decl_begin - pos);
    out += "/* gc2cl: " + f.name + " is not translated: " + reason + " */";
    pos = f.body_end;
  }
  out += cl_text.substr(pos);
  return out;
}

DowngradeResult downgrade_kernels(const std::vector<Diagnostic>& diagnostics,
                                  const std::string& source_path, const std::string& cl_path,
                                  const std::string& cl_text,
                                  const std::vector<DeviceFunctionRecord>& functions,
                                  std::vector<KernelRecord>* kernels) {
  DowngradeResult result;
  // Most TUs have no finding at all: then nothing is cut and the .cl is not scanned again (the
  // scan re-masks the whole text, ~5% of a translation's instructions).
  bool any = false, any_in_cl = false;
  for (const Diagnostic& d : diagnostics) {
    if (!means_untranslated(d)) continue;
    any = true;
    any_in_cl = any_in_cl || d.file == cl_path;
  }
  if (!any) {
    result.cl_text = cl_text;
    return result;
  }
  std::map<std::string, const Diagnostic*> finding;  // function -> first finding
  const std::vector<FoundFunction> found = any_in_cl ? find_definitions(cl_text) : std::vector<FoundFunction>{};
  for (const Diagnostic& d : diagnostics) {
    if (!means_untranslated(d)) continue;
    if (d.file == source_path) {
      for (const DeviceFunctionRecord& f : functions)
        if (d.line >= f.first_line && d.line <= f.last_line && finding.count(f.name) == 0)
          finding[f.name] = &d;
    } else if (d.file == cl_path) {
      for (const FoundFunction& f : found)
        if (d.line >= line_at(cl_text, f.decl_begin) && d.line <= line_at(cl_text, f.body_end) &&
            finding.count(f.name) == 0)
          finding[f.name] = &d;
    }
  }
  std::map<std::string, std::string> reasons;
  for (const DeviceFunctionRecord& f : functions) {
    auto own = finding.find(f.name);
    if (own != finding.end()) {
      reasons[f.name] = own->second->message + " (" + own->second->file + ":" +
                        std::to_string(own->second->line) + ")";
      continue;
    }
    for (const std::string& h : f.uses) {
      auto it = finding.find(h);
      if (it != finding.end()) {
        reasons[f.name] = "calls '" + h + "', whose code still holds: " + it->second->message +
                          " (" + it->second->file + ":" + std::to_string(it->second->line) + ")";
        break;
      }
    }
  }
  for (KernelRecord& k : *kernels) {
    auto it = reasons.find(k.name);
    if (it == reasons.end() || k.status != "translated") continue;
    k.status = "unsupported";
    k.reason = it->second;
    k.cl_file.clear();
  }
  for (const DeviceFunctionRecord& f : functions)
    if (reasons.count(f.name) != 0) result.omitted.push_back(f.name);
  result.cl_text = result.omitted.empty() ? cl_text : omit_device_functions(cl_text, result.omitted, "see the report");
  return result;
}

}  // namespace gc2cl
