#include "pipeline/translate_unit.h"

#include <algorithm>
#include <utility>

#include "translate/kernel_status.h"

namespace gc2cl {

Document with_final_text(const Document& doc, const std::string& final_text, const char* rule) {
  const std::string& t = doc.text();
  if (t == final_text) return doc;
  std::size_t p = 0;
  while (p < t.size() && p < final_text.size() && t[p] == final_text[p]) ++p;
  std::size_t s = 0;
  while (s < t.size() - p && s < final_text.size() - p &&
         t[t.size() - 1 - s] == final_text[final_text.size() - 1 - s]) {
    ++s;
  }
  Edit e{Span{p, t.size() - s}, final_text.substr(p, final_text.size() - s - p), rule};
  return doc.with_edits({e});
}

UnitResult translate_unit(const std::shared_ptr<const SourceText>& source, const Structure& structure,
                          SplitOptions options, const std::string& cpp_path, const std::string& cl_path,
                          const RuleEngine& engine, RuleHits* hits, const DeviceCheck& check) {
  UnitResult u;
  SplitResult split = split_cuda_tu(*source, structure, options);
  u.diagnostics = split.diagnostics;
  std::vector<Piece> host_pieces = std::move(split.host);
  if (!split.device.empty()) {
    const std::vector<KernelRecord> planned = split.kernels;
    ApplyOutcome dev = engine.apply(Document::from_pieces(cl_path, source, split.device), Scope::Device, hits);
    u.failed = u.failed || dev.failed;
    std::vector<Diagnostic> dev_diags = std::move(dev.diagnostics);
    for (Diagnostic& d : engine.scan_leftovers(dev.document, Scope::Device)) dev_diags.push_back(std::move(d));
    DowngradeResult down = downgrade_kernels(dev_diags, options.relative_path, cl_path, dev.document.text(),
                                             split.device_functions, &split.kernels);
    u.diagnostics.insert(u.diagnostics.end(), dev_diags.begin(), dev_diags.end());
    u.device = with_final_text(dev.document, down.cl_text, "generator/kernel-downgrade");
    if (check) check(&u.device, &split.kernels, &u.diagnostics);
    u.has_device = true;
    // Kernels cut after the split: split the host again so that their launches become stubs too.
    for (std::size_t k = 0; k < planned.size() && k < split.kernels.size(); ++k) {
      if (planned[k].status == "translated" && split.kernels[k].status != "translated")
        options.not_translated[split.kernels[k].name] = split.kernels[k].reason;
    }
    if (!options.not_translated.empty() && !u.failed) {
      SplitResult again = split_cuda_tu(*source, structure, options);
      host_pieces = std::move(again.host);
      // Its launch findings replace the first split's (they now cover the cut kernels too).
      auto is_launch_stub = [](const Diagnostic& d) { return d.code == "GC2CL-W208"; };
      u.diagnostics.erase(std::remove_if(u.diagnostics.begin(), u.diagnostics.end(), is_launch_stub),
                          u.diagnostics.end());
      for (Diagnostic& d : again.diagnostics)
        if (is_launch_stub(d)) u.diagnostics.push_back(std::move(d));
    }
  }
  u.kernels = std::move(split.kernels);
  ApplyOutcome host = engine.apply(Document::from_pieces(cpp_path, source, host_pieces), Scope::Host, hits);
  u.failed = u.failed || host.failed;
  u.diagnostics.insert(u.diagnostics.end(), host.diagnostics.begin(), host.diagnostics.end());
  for (Diagnostic& d : engine.scan_leftovers(host.document, Scope::Host)) u.diagnostics.push_back(std::move(d));
  u.host = std::move(host.document);
  return u;
}

}  // namespace gc2cl
