// One CUDA translation unit through the whole translation: the CUDA split, the ruleset's phases on
// the host and device documents, the leftover scans, the kernel downgrade, an optional build check
// of the .cl, and a second split when kernels were cut after the first one, so that their host
// launches become stubs as well. `translate` and the golden-case driver both run exactly this.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cuda_split.h"
#include "diagnostic.h"
#include "rules/apply.h"
#include "rules/document.h"
#include "source_text.h"
#include "structure.h"

namespace gc2cl {

struct UnitResult {
  bool failed = false;                  // a rule phase failed (overlapping edits, ...)
  std::vector<Diagnostic> diagnostics;  // in the order found; callers sort
  Document host;                        // the .cpp
  bool has_device = false;
  Document device;                      // the .cl
  std::vector<KernelRecord> kernels;
};

// Runs after the downgrade on the final .cl (`translate --check` builds it there and cuts the
// kernels that break the build, updating their records).
using DeviceCheck = std::function<void(Document* device, std::vector<KernelRecord>* kernels,
                                       std::vector<Diagnostic>* diagnostics)>;

// `options` names the TU (relative_path, cl_file), the target and the export's headers;
// `cpp_path`/`cl_path` name the output documents.
UnitResult translate_unit(const std::shared_ptr<const SourceText>& source, const Structure& structure,
                          SplitOptions options, const std::string& cpp_path, const std::string& cl_path,
                          const RuleEngine& engine, RuleHits* hits, const DeviceCheck& check = {});

// Re-expresses a text change made after the phases (kernel downgrade, build isolation) as one edit,
// so the provenance of the rest of the document stays exact.
Document with_final_text(const Document& doc, const std::string& final_text, const char* rule);

}  // namespace gc2cl
