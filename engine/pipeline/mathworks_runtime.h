// MathWorks runtime sources that GPU Coder copies into an export (MW*.cpp/.hpp/.cu: launch-
// parameter and thread-index utilities, the memory manager, error codes, library wrappers,
// deep-learning layers). They are not generated code: translating them as such collides with
// helper_runtime's own versions. Each file is either replaced by helper_runtime's header of the
// same name, or left untranslated and reported as a library gc2cl does not map.
#pragma once
#include <string>

namespace gc2cl {

struct RuntimeFile {
  bool is_runtime = false;
  std::string family;      // "launch utilities", "deep-learning runtime (cuDNN/TensorRT)", ...
  bool replaced = false;   // helper_runtime provides it: the export's copy is not emitted
  std::string replacement; // the helper_runtime header that stands for it ("" when not replaced)
};

// `relative_path` of an export file; `helper_include` = helper_runtime/include (looked in for a
// replacement of the same stem, .hpp or .h).
RuntimeFile classify_runtime_file(const std::string& relative_path, const std::string& helper_include);

}  // namespace gc2cl
