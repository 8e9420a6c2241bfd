// The split of one CUDA translation unit into an OpenCL C 1.2 device document (.cl) and a plain
// C++17 host document (.cpp): kernel signatures, __device__ helpers, launches -> helper-runtime
// calls, argument packing. The YAML rule phases run on the two documents afterwards.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "diagnostic.h"
#include "piece.h"
#include "source_text.h"
#include "structure.h"
#include "target_profile.h"

namespace gc2cl {

struct KernelRecord {
  std::string name;            // OpenCL name (after overload renaming)
  std::string cuda_name;       // name in the .cu
  std::string file;            // source file, relative to the export root
  int line = 0;                // line of the definition
  std::string cl_file;         // relative path of the emitted .cl, "" when unsupported
  std::string status;          // "translated" | "unsupported"
  std::string reason;          // why unsupported, "" otherwise
  int param_count = 0;         // OpenCL kernel arguments after packing
  int param_bytes = 0;         // bytes of kernel arguments after packing (pointers count 8)
  int original_param_count = 0;
  bool packed = false;
  bool exceeds_target_limits = false;
};

// One header of the export the TU may include (e.g. "frenet_planner_types.h"), so that the struct
// types kernels use can be inlined into the .cl. Paths are relative to the export root.
struct HeaderSource {
  std::string relative_path;
  const SourceText* text = nullptr;
};

struct ExternalHelpers;  // translate/external_helpers.h

struct SplitOptions {
  std::string relative_path;   // "frenet_planner.cu", relative to the export root
  std::string cl_file;         // "frenet_planner.cl": what the host code loads
  TargetProfile target;
  std::vector<HeaderSource> headers;  // the export's headers; may be empty
  // Kernels (.cl names) found untranslatable after the device phases (a construct the rules report,
  // a failing `--check` build) -> why. Splitting again with them makes their launches stubs.
  std::map<std::string, std::string> not_translated;
  // __device__ helpers other TUs of the export define (relocatable device code); may be null.
  const ExternalHelpers* external = nullptr;
};

// A function emitted into the .cl, with the .cu lines it came from, so that diagnostics the device
// rule phases raise can be charged to the kernels that contain or call it (kernel_status.h).
struct DeviceFunctionRecord {
  std::string name;             // name in the .cl
  bool is_kernel = false;
  int first_line = 0;           // definition lines in the .cu (inclusive)
  int last_line = 0;
  std::vector<std::string> uses;  // helpers it calls, directly or not (names in the .cl)
};

struct SplitResult {
  std::vector<Piece> host;     // the .cpp document
  std::vector<Piece> device;   // the .cl document; empty when the TU has no device code
  std::vector<KernelRecord> kernels;
  std::vector<Diagnostic> diagnostics;  // unsupported constructs (file:line:col, code, reason)
  std::vector<DeviceFunctionRecord> device_functions;  // what the .cl holds, in order
};

SplitResult split_cuda_tu(const SourceText& source, const Structure& structure,
                          const SplitOptions& options);

}  // namespace gc2cl
