#include "pipeline/mathworks_runtime.h"

#include <filesystem>

namespace gc2cl {

namespace fs = std::filesystem;

namespace {
bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }
bool contains(const std::string& s, const char* p) { return s.find(p) != std::string::npos; }

// The family of a MathWorks runtime file by its stem; "" for generated code. MW_*.h files
// (MW_target_hardware_resources.h) are generated per model and stay generated code.
std::string family_of(const std::string& stem) {
  if (stem == "cnn_api" || stem == "shared_layers_export_macros") return "deep-learning runtime (cuDNN/TensorRT)";
  if (!starts_with(stem, "MW") || starts_with(stem, "MW_")) return "";
  if (contains(stem, "Layer") || contains(stem, "TargetNetwork") || contains(stem, "CNN") ||
      contains(stem, "KernelHeaders") || contains(stem, "PtxUtils") || contains(stem, "Tensor"))
    return "deep-learning runtime (cuDNN/TensorRT)";
  if (stem == "MWCudaDimUtility" || stem == "MWLaunchParametersUtilities") return "launch utilities";
  if (stem == "MWMemoryManager" || stem == "MWCudaMemoryFunctions") return "memory manager";
  if (stem == "MWErrorCodeUtils") return "error codes";
  if (stem == "MWAtomicUtility" || stem == "MWShuffleUtility") return "device utilities";
  if (contains(stem, "CUBLAS")) return "cuBLAS utilities";
  if (contains(stem, "CUSOLVER")) return "cuSOLVER utilities";
  if (contains(stem, "CUFFT")) return "cuFFT utilities";
  if (contains(stem, "Sort")) return "sort utilities (Thrust)";
  if (contains(stem, "Scan")) return "scan utilities (Thrust)";
  return "MathWorks runtime";
}
}  // namespace

RuntimeFile classify_runtime_file(const std::string& relative_path, const std::string& helper_include) {
  RuntimeFile r;
  const fs::path p(relative_path);
  const std::string stem = p.stem().string();
  const std::string ext = p.extension().string();
  if (ext != ".cu" && ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".cuh") return r;
  r.family = family_of(stem);
  if (r.family.empty()) return r;
  r.is_runtime = true;
  std::error_code ec;
  for (const char* e : {".hpp", ".h"}) {
    if (fs::is_regular_file(fs::path(helper_include) / (stem + e), ec)) {
      r.replaced = true;
      r.replacement = stem + e;
      break;
    }
  }
  return r;
}

}  // namespace gc2cl
