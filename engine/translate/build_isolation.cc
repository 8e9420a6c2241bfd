#include "translate/build_isolation.h"

#include <map>

#include "translate/code_search.h"
#include "translate/kernel_status.h"

namespace gc2cl {
namespace {

std::string first_line(const std::string& log) {
  const std::size_t nl = log.find('\n');
  return nl == std::string::npos ? log : log.substr(0, nl);
}

void downgrade(KernelRecord* k, const std::string& log) {
  k->status = "unsupported";
  k->reason = "the OpenCL build fails: " + first_line(log);
  k->cl_file.clear();
}

}  // namespace

namespace {

// Lines of "NAME:L:C: error: ..." in a (normalised) build log, with the line text.
std::vector<std::pair<int, std::string>> error_lines(const std::string& log) {
  std::vector<std::pair<int, std::string>> out;
  std::size_t pos = 0;
  while (pos < log.size()) {
    std::size_t nl = log.find('\n', pos);
    if (nl == std::string::npos) nl = log.size();
    const std::string line = log.substr(pos, nl - pos);
    pos = nl + 1;
    const std::size_t e = line.find(": error: ");
    if (e == std::string::npos) continue;
    // FILE:L:C before the marker
    const std::size_t c2 = line.rfind(':', e - 1);
    if (c2 == std::string::npos || c2 == 0) continue;
    const std::size_t c1 = line.rfind(':', c2 - 1);
    if (c1 == std::string::npos) continue;
    const std::string num = line.substr(c1 + 1, c2 - c1 - 1);
    if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos) continue;
    out.emplace_back(std::stoi(num), line);
  }
  return out;
}

// Cuts the functions (kernels or helpers) an error line falls in, then everything that calls a
// cut function, and rebuilds, a few rounds; one build per round. False when an error is outside
// every function (a type, a macro): the per-kernel search then decides.
bool isolate_by_error_lines(const std::string& cl_text, const ClBuilder& build, std::string log,
                            std::map<std::string, std::string>* cut, std::string* result_text) {
  for (int round = 0; round < 6; ++round) {
    const std::vector<FoundFunction> funcs = find_definitions(cl_text);
    const auto errors = error_lines(log);
    if (errors.empty()) return false;
    bool placed_all = true, progress = false;
    for (const auto& [line, text] : errors) {
      const FoundFunction* in = nullptr;
      for (const FoundFunction& f : funcs)
        if (line >= line_at(cl_text, f.decl_begin) && line <= line_at(cl_text, f.body_end)) in = &f;
      if (in == nullptr) {
        placed_all = false;
        continue;
      }
      if (cut->emplace(in->name, "the OpenCL build fails: " + text).second) progress = true;
    }
    if (!placed_all || !progress) return false;
    for (bool grew = true; grew;) {  // callers of what is cut go too
      grew = false;
      for (const FoundFunction& f : funcs) {
        if (cut->count(f.name) != 0) continue;
        for (const auto& [name, why] : *cut) {
          if (!calls_function(cl_text, Span{f.decl_begin, f.body_end}, name)) continue;
          static const std::string k_lead = "the OpenCL build fails: ";
          // A caller's reason names the function that breaks and the error, through any chain.
          cut->emplace(f.name, why.compare(0, k_lead.size(), k_lead) == 0
                                   ? "calls '" + name + "', whose OpenCL build fails: " + why.substr(k_lead.size())
                                   : why);
          grew = true;
          break;
        }
      }
    }
    std::vector<std::string> names;
    for (const auto& [name, why] : *cut) names.push_back(name);
    *result_text = omit_device_functions(cl_text, names, "the OpenCL build fails (see the report)");
    log.clear();
    if (build(*result_text, &log)) return true;
  }
  return false;
}

}  // namespace

IsolationResult isolate_unbuildable_kernels(const std::string& cl_text, const ClBuilder& build,
                                            std::vector<KernelRecord>* kernels) {
  IsolationResult r;
  std::string log;
  if (build(cl_text, &log)) {
    r.built = true;
    r.cl_text = cl_text;
    return r;
  }
  r.log = log;
  // First by the build errors' lines: one build per round, helpers included.
  std::map<std::string, std::string> cut;
  std::string text;
  if (isolate_by_error_lines(cl_text, build, log, &cut, &text)) {
    for (KernelRecord& k : *kernels) {
      auto it = cut.find(k.name);
      if (it == cut.end() || k.status != "translated") continue;
      k.status = "unsupported";
      k.reason = it->second;
      k.cl_file.clear();
      r.failing.push_back(k.name);
    }
    r.built = true;
    r.cl_text = text;
    return r;
  }
  // Otherwise each kernel alone, the others cut.
  std::vector<std::string> translated;
  for (const KernelRecord& k : *kernels)
    if (k.status == "translated") translated.push_back(k.name);
  for (const std::string& name : translated) {
    std::vector<std::string> others;
    for (const std::string& o : translated)
      if (o != name) others.push_back(o);
    std::string alone_log;
    if (!build(omit_device_functions(cl_text, others, "isolation build"), &alone_log)) {
      r.failing.push_back(name);
      for (KernelRecord& k : *kernels)
        if (k.name == name) downgrade(&k, alone_log);
    }
  }
  r.cl_text = omit_device_functions(cl_text, r.failing, "the OpenCL build fails (see the report)");
  std::string final_log;
  r.built = build(r.cl_text, &final_log);
  if (!r.built) {
    // Something shared (a helper, a type) fails: nothing in this file can be counted as built.
    for (KernelRecord& k : *kernels)
      if (k.status == "translated") {
        r.failing.push_back(k.name);
        downgrade(&k, final_log);
      }
  }
  return r;
}

}  // namespace gc2cl
