// The fixture's texts imitate GPU Coder output and its translation; the edits list mirrors what
// the pipeline's provenance records (rule id, source span -> output span).
#include "review_fixture.h"

#include <sys/stat.h>

#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace gc2cl::testing {
namespace {

const char k_cu[] = R"(// mini.cu: GPU Coder style export <one kernel> & "quotes"
#include "mini.h"
#include "cuda_runtime.h"

static __global__ __launch_bounds__(256, 1) void mini_kernel1(const real_T x[256], real_T y[256])
{
  int32_T i;
  i = static_cast<int32_T>(blockIdx.x * 256U + threadIdx.x);
  if (i < 256) {
    y[i] = 2.0 * x[i];
  }
}

void mini(const real_T x[256], real_T y[256])
{
  real_T (*gpu_x)[256];
  real_T (*gpu_y)[256];
  cudaMalloc(&gpu_y, 2048UL);
  cudaMalloc(&gpu_x, 2048UL);
  cudaMemcpy(gpu_x, (void *)&x[0], 2048UL, cudaMemcpyHostToDevice);
  mini_kernel1<<<1U, 256U>>>(*gpu_x, *gpu_y);
  cudaMemcpy(&y[0], gpu_y, 2048UL, cudaMemcpyDeviceToHost);
  __shfl_down_sync(0xffffffffU, 1, 1);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
// a long line, so the page's layout is tested with code wider than its pane: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx
)";

const char k_cpp[] = R"(// mini.cu: GPU Coder style export <one kernel> & "quotes"
#include "mini.h"
#include "opencl_helper.h"
static const gc2cl::ProgramRef gc2cl_program{"mini.cl", nullptr};

void mini(const real_T x[256], real_T y[256])
{
  real_T (*gpu_x)[256];
  real_T (*gpu_y)[256];
  cudaMalloc(&gpu_y, 2048UL);
  cudaMalloc(&gpu_x, 2048UL);
  cudaMemcpy(gpu_x, (void *)&x[0], 2048UL, cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "mini_kernel1", 1U, 256U,
                {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_y)});
  cudaMemcpy(&y[0], gpu_y, 2048UL, cudaMemcpyDeviceToHost);
  __shfl_down_sync(0xffffffffU, 1, 1);
  cudaFree(*gpu_x);
  cudaFree(*gpu_y);
}
// a long line, so the page's layout is tested with code wider than its pane: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx
)";

const char k_cl[] = R"(#include "gc2cl_device.h"
__kernel void mini_kernel1(__global const real_T *x, __global real_T *y)
{
  int32_T i;
  i = (int32_T)(get_group_id(0) * 256U + get_local_id(0));
  if (i < 256) {
    y[i] = 2.0 * x[i];
  }
}
)";

const char k_h[] = "#ifndef MINI_H\n#define MINI_H\n#include \"rtwtypes.h\"\n"
                   "void mini(const real_T x[256], real_T y[256]);\n#endif\n";

struct Edit {
  const char* rule;
  const char* source;   // substring of the original ("" = insertion at the running position)
  const char* output;   // substring of the output ("" = deletion)
};

int line_of(const std::string& text, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

// Finds each edit's substrings in order, so repeated text maps to the right occurrence.
nlohmann::json spans(const std::string& original, const std::string& output,
                     const std::vector<Edit>& edits) {
  nlohmann::json list = nlohmann::json::array();
  std::size_t src_at = 0, out_at = 0;
  for (const Edit& e : edits) {
    std::size_t s = std::string(e.source).empty() ? src_at : original.find(e.source, src_at);
    std::size_t o = std::string(e.output).empty() ? out_at : output.find(e.output, out_at);
    if (s == std::string::npos || o == std::string::npos) return nullptr;
    std::size_t s_end = s + std::string(e.source).size(), o_end = o + std::string(e.output).size();
    nlohmann::json record = {{"rule", e.rule},
                             {"source_file", "mini.cu"},
                             {"output", {{"begin", o}, {"end", o_end}, {"line", line_of(output, o)}}}};
    if (std::string(e.source).empty() && std::string(e.rule) == "generator/device-prelude") {
      // Generated text standing for no source bytes: the report writes no source span.
    } else {
      record["source"] = {{"begin", s}, {"end", s_end}, {"line", line_of(original, s)}};
    }
    list.push_back(record);
    src_at = s_end;
    out_at = o_end;
  }
  return list;
}

bool write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  return static_cast<bool>(out);
}

}  // namespace

std::vector<RuleInfo> fixture_rule_descriptions() {
  return {
      {"gpucoder/include-cuda-runtime", 0, "cuda_runtime.h becomes the helper runtime header",
       "supported", ""},
      {"gpucoder/static-cast", 0, "static_cast<T>(e) becomes (T)(e) in OpenCL C", "supported", ""},
      {"gpucoder/block-index", 0, "blockIdx.x -> get_group_id(0)", "supported", ""},
      {"gpucoder/thread-index", 0, "threadIdx.x -> get_local_id(0)", "supported", ""},
      {"gpucoder/warp-shuffle", 0, "warp shuffles have no OpenCL 1.2 equivalent", "unsupported",
       "warp shuffle is not supported"},
      {"gpucoder/cublas-call", 0, "cuBLAS calls are reported", "unsupported", ""},
      {"leftover/host-cuda", 0, "CUDA token left in host code", "leftover check", ""},
      {"leftover/threadIdx", 0, "threadIdx left in device code", "leftover check", ""},
  };
}

bool write_review_fixture(const std::string& root) {
  std::string ex = root + "/export", out = root + "/out";
  ::mkdir(root.c_str(), 0755);
  ::mkdir(ex.c_str(), 0755);
  ::mkdir(out.c_str(), 0755);
  const std::string cu = k_cu, cpp = k_cpp, cl = k_cl, h = k_h;

  nlohmann::json cpp_prov = spans(cu, cpp, {
      {"gpucoder/include-cuda-runtime", "#include \"cuda_runtime.h\"\n",
       "#include \"opencl_helper.h\"\nstatic const gc2cl::ProgramRef gc2cl_program{\"mini.cl\", nullptr};\n"},
      {"generator/device-split",
       "static __global__ __launch_bounds__(256, 1) void mini_kernel1(const real_T x[256], real_T y[256])\n"
       "{\n  int32_T i;\n  i = static_cast<int32_T>(blockIdx.x * 256U + threadIdx.x);\n"
       "  if (i < 256) {\n    y[i] = 2.0 * x[i];\n  }\n}\n", ""},
      {"generator/launch", "mini_kernel1<<<1U, 256U>>>(*gpu_x, *gpu_y);",
       "gc2cl::launch(gc2cl_program, \"mini_kernel1\", 1U, 256U,\n"
       "                {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_y)});"},
  });
  nlohmann::json cl_prov = spans(cu, cl, {
      {"generator/device-prelude", "", "#include \"gc2cl_device.h\"\n"},
      {"generator/kernel-signature",
       "static __global__ __launch_bounds__(256, 1) void mini_kernel1(const real_T x[256], real_T y[256])",
       "__kernel void mini_kernel1(__global const real_T *x, __global real_T *y)"},
      {"gpucoder/static-cast", "static_cast<int32_T>(", "(int32_T)("},
      {"gpucoder/block-index", "blockIdx.x", "get_group_id(0)"},
      {"gpucoder/thread-index", "threadIdx.x", "get_local_id(0)"},
  });
  if (cpp_prov.is_null() || cl_prov.is_null()) return false;
  nlohmann::json provenance = {{"mini.cpp", cpp_prov}, {"mini.cl", cl_prov}};

  std::size_t shfl_line = 23;
  nlohmann::json report = {
      {"gc2cl_version", "0.1.0"},
      {"report_version", 1},
      {"ruleset", "gpucoder"},
      {"export", "mini"},
      {"target", "pocl-cpu"},
      {"files",
       {{{"source", "mini.cu"}, {"kind", "cuda_tu"}, {"outputs", {"mini.cpp", "mini.cl"}}},
        {{"source", "mini.h"}, {"kind", "header"}, {"outputs", {"mini.h"}}}}},
      {"kernels",
       {{{"name", "mini_kernel1"}, {"cuda_name", "mini_kernel1"}, {"file", "mini.cu"}, {"line", 5},
         {"cl_file", "mini.cl"}, {"status", "translated"}, {"reason", ""}, {"param_count", 2},
         {"param_bytes", 16}, {"original_param_count", 2}, {"packed", false},
         {"exceeds_target_limits", false}},
        {{"name", "mini_reduce"}, {"cuda_name", "mini_reduce"}, {"file", "mini.cu"}, {"line", 23},
         {"cl_file", ""}, {"status", "unsupported"}, {"reason", "warp shuffle"}, {"param_count", 0},
         {"param_bytes", 0}, {"original_param_count", 0}, {"packed", false},
         {"exceeds_target_limits", false}}}},
      {"rules",
       {{"gpucoder/include-cuda-runtime", 1}, {"gpucoder/static-cast", 1},
        {"gpucoder/block-index", 1}, {"gpucoder/thread-index", 1}, {"gpucoder/warp-shuffle", 1},
        {"gpucoder/cublas-call", 0}}},
      {"rules_never_fired", {"gpucoder/cublas-call"}},
      {"diagnostics",
       {{{"code", "GC2CL-W201"}, {"severity", "warning"}, {"file", "mini.cu"}, {"line", shfl_line},
         {"col", 3}, {"rule", "gpucoder/warp-shuffle"}, {"message", "warp shuffle <__shfl_down_sync> is not supported"},
         {"hint", "rewrite the reduction as a work-group reduction"}},
        {{"code", "GC2CL-W302"}, {"severity", "warning"}, {"file", "mini.cpp"}, {"line", 16},
         {"col", 3}, {"rule", "leftover/host-cuda"}, {"message", "CUDA token '__shfl_down_sync' left in host code"},
         {"hint", ""}}}},
      {"provenance", provenance},
  };
  return write(ex + "/mini.cu", cu) && write(ex + "/mini.h", h) && write(out + "/mini.cpp", cpp) &&
         write(out + "/mini.cl", cl) && write(out + "/mini.h", h) &&
         write(out + "/gc2cl-report.json", report.dump(2) + "\n");
}

}  // namespace gc2cl::testing
