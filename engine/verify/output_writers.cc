#include "verify/output_writers.h"

#include <algorithm>
#include <filesystem>

#include <re2/re2.h>

#include "file_bytes.h"
#include "pipeline/inventory.h"
#include "source_text.h"
#include "structure.h"

namespace fs = std::filesystem;

namespace gc2cl {

std::map<std::string, std::vector<KernelRef>> output_writers(const std::string& export_dir) {
  std::map<std::string, std::vector<KernelRef>> writers;
  const Inventory inv = take_inventory(export_dir);
  const RE2 word("\\b(?:gpu_)?([A-Za-z_]\\w*)\\b");
  for (const InventoryEntry& e : inv.files) {
    if (e.kind != FileKind::CudaTu) continue;
    std::string bytes;
    if (!read_file((fs::path(export_dir) / e.relative_path).string(), &bytes)) continue;
    const SourceText text(e.relative_path, std::move(bytes));
    const Structure s = scan_structure(text);
    for (const Launch& l : s.launches) {
      const Function* kernel = nullptr;
      for (const Function& f : s.functions) {
        if (f.kind == FunctionKind::Global && f.name == l.kernel && f.params.size() == l.args.size()) {
          kernel = &f;
          if (f.is_definition) break;
        }
      }
      if (kernel == nullptr) continue;
      const KernelRef ref{kernel->name, e.relative_path, text.line_col(kernel->name_span.begin).line};
      for (std::size_t i = 0; i < l.args.size(); ++i) {
        const Param& p = kernel->params[i];
        if (p.is_const || (p.pointer_depth == 0 && !p.is_array)) continue;
        re2::StringPiece in(l.args[i]);
        std::string name;
        while (RE2::FindAndConsume(&in, word, &name)) {
          std::vector<KernelRef>& list = writers[name];
          if (std::none_of(list.begin(), list.end(),
                           [&](const KernelRef& k) { return k.name == ref.name; })) {
            list.push_back(ref);
          }
        }
      }
    }
  }
  for (auto& w : writers) {
    std::sort(w.second.begin(), w.second.end(),
              [](const KernelRef& a, const KernelRef& b) { return a.name < b.name; });
  }
  return writers;
}

std::vector<KernelRef> writers_of(const std::map<std::string, std::vector<KernelRef>>& writers,
                                  const std::string& output) {
  auto it = writers.find(output);
  if (it != writers.end()) return it->second;
  if (output.size() > 5 && output.compare(output.size() - 5, 5, "_data") == 0) {
    it = writers.find(output.substr(0, output.size() - 5));
    if (it != writers.end()) return it->second;
  }
  it = writers.find(output + "_data");  // an emxArray output's elements: gpu_NAME_data
  if (it != writers.end()) return it->second;
  return {};
}

}  // namespace gc2cl
