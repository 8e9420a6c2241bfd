// Structure scan over the shapes GPU Coder writes (gpucoder_patterns.md §2-3), the near misses it
// must ignore, located problems, hostile input, and split_top_level.
#include "structure.h"

#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

namespace gc2cl {
namespace {

std::string at(const SourceText& s, Span span) { return s.bytes().substr(span.begin, span.size()); }

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : " | ") + s;
  return out;
}

// One line per parameter: "type|name|const|ptr|array[extent]|ref".
std::string describe(const Param& p) {
  std::ostringstream o;
  o << p.type << "|" << p.name << "|" << (p.is_const ? "const" : "") << "|" << p.pointer_depth
    << "|" << (p.is_array ? "[" + p.array_extent + "]" : "") << "|" << (p.is_reference ? "&" : "");
  return o.str();
}
std::string describe(const Function& f) {
  std::string out;
  for (const Param& p : f.params) out += (out.empty() ? "" : ", ") + describe(p);
  return out;
}

const char* kind_name(FunctionKind k) {
  switch (k) {
    case FunctionKind::Host: return "host";
    case FunctionKind::Global: return "global";
    case FunctionKind::Device: return "device";
    case FunctionKind::HostDevice: return "host_device";
  }
  return "?";
}

// Expected function: kind, name, definition?, static, inline, return type, launch bounds, params,
// line of the name.
struct FnCase {
  const char* kind;
  std::string name;
  bool definition;
  bool is_static;
  bool is_inline;
  std::string return_type;
  std::string launch_bounds;
  std::string params;
  int line;
};

void check_functions(const SourceText& src, const Structure& s, const std::vector<FnCase>& want) {
  std::string actual;
  for (const Function& f : s.functions)
    actual += std::string(kind_name(f.kind)) + " " + f.name + (f.is_definition ? " def" : " proto") +
              " (" + describe(f) + ") line " + std::to_string(src.line_col(f.name_span.begin).line) +
              "\n";
  INFO("actual functions:\n" << actual);
  REQUIRE(s.functions.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const Function& f = s.functions[i];
    const FnCase& w = want[i];
    INFO("function " << i << " " << f.name);
    CHECK(std::string(kind_name(f.kind)) == w.kind);
    CHECK(f.name == w.name);
    CHECK(at(src, f.name_span) == w.name);
    CHECK(f.is_definition == w.definition);
    CHECK(f.is_static == w.is_static);
    CHECK(f.is_inline == w.is_inline);
    CHECK(f.return_type == w.return_type);
    CHECK(f.launch_bounds == w.launch_bounds);
    CHECK(describe(f) == w.params);
    CHECK(src.line_col(f.name_span.begin).line == w.line);
    // Spans: the signature ends at ')', the parameter span sits inside it, the body is braces.
    CHECK(src.bytes()[f.signature.end - 1] == ')');
    CHECK(src.bytes()[f.params_span.begin - 1] == '(');
    CHECK(f.decl.begin == f.signature.begin);
    if (f.is_definition) {
      CHECK(src.bytes()[f.body.begin] == '{');
      CHECK(src.bytes()[f.body.end - 1] == '}');
      CHECK(f.decl.end == f.body.end);
    } else {
      CHECK(f.body.empty());
      CHECK(src.bytes()[f.decl.end - 1] == ';');
    }
  }
}

struct LaunchCase {
  std::string kernel;
  std::string config;  // joined with " | "
  std::string args;
  int line;
  int enclosing;
};

void check_launches(const SourceText& src, const Structure& s, const std::vector<LaunchCase>& want) {
  std::string actual;
  for (const Launch& l : s.launches)
    actual += l.kernel + " <<<" + joined(l.config) + ">>> (" + joined(l.args) + ") line " +
              std::to_string(src.line_col(l.statement.begin).line) + " in " +
              std::to_string(l.enclosing_function) + "\n";
  INFO("actual launches:\n" << actual);
  REQUIRE(s.launches.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const Launch& l = s.launches[i];
    INFO("launch " << i);
    CHECK(l.kernel == want[i].kernel);
    CHECK(at(src, l.name_span) == want[i].kernel);
    CHECK(joined(l.config) == want[i].config);
    CHECK(joined(l.args) == want[i].args);
    CHECK(src.line_col(l.statement.begin).line == want[i].line);
    CHECK(l.enclosing_function == want[i].enclosing);
    CHECK(src.bytes()[l.statement.end - 1] == ';');
    REQUIRE(l.config_spans.size() == l.config.size());
    REQUIRE(l.arg_spans.size() == l.args.size());
  }
}

std::string problems_text(const Structure& s) {
  std::string out;
  for (const Diagnostic& d : s.problems) out += format_diagnostic(d) + "\n";
  return out;
}

TEST_CASE("structure: R2017b style - pointer params, inline index formula, 1.x launch") {
  const std::string text =
      "#include \"rt_nonfinite.h\"\n"
      "#include \"myfun.h\"\n"
      "\n"
      "/* Function Declarations */\n"
      "static __global__ void myfun_kernel1(const real_T *x, real_T *y);\n"
      "\n"
      "/* Function Definitions */\n"
      "/*\n"
      " * Arguments    : uint3 blockArg\n"
      " *                uint3 gridArg\n"
      " *                const real_T *x\n"
      " * Return Type  : void\n"
      " */\n"
      "static __global__ __launch_bounds__(512, 1) void myfun_kernel1(const real_T *x, real_T *y)\n"
      "{\n"
      "  int32_T i;\n"
      "  i = (int32_T)(((((gridDim.x * gridDim.y * blockIdx.z + gridDim.x * blockIdx.y)\n"
      "                  + blockIdx.x) * (blockDim.x * blockDim.y * blockDim.z) +\n"
      "                 threadIdx.z * blockDim.x * blockDim.y) + threadIdx.y * blockDim.x)\n"
      "                + threadIdx.x);\n"
      "  if (i < 100) {\n"
      "    y[i] = x[i] * 2.0;\n"
      "  }\n"
      "}\n"
      "\n"
      "void myfun(const real_T x[100], real_T y[100])\n"
      "{\n"
      "  real_T *gpu_x;\n"
      "  real_T *gpu_y;\n"
      "  cudaMalloc(&gpu_y, 800ULL);\n"
      "  cudaMemcpy((void *)gpu_x, (void *)&x[0], 800ULL, cudaMemcpyHostToDevice);\n"
      "  myfun_kernel1<<<dim3(1U, 1U, 1U), dim3(128U, 1U, 1U)>>>\n"
      "    (gpu_x, gpu_y);\n"
      "  cudaFree(gpu_x);\n"
      "}\n";
  SourceText src("myfun.cu", text);
  Structure s = scan_structure(src);
  CHECK(problems_text(s) == "");
  check_functions(src, s,
                  {{"global", "myfun_kernel1", false, true, false, "void", "",
                    "real_T|x|const|1||, real_T|y||1||", 5},
                   {"global", "myfun_kernel1", true, true, false, "void", "512, 1",
                    "real_T|x|const|1||, real_T|y||1||", 14},
                   {"host", "myfun", true, false, false, "void", "",
                    "real_T|x|const|0|[100]|, real_T|y||0|[100]|", 26}});
  check_launches(src, s, {{"myfun_kernel1", "dim3(1U, 1U, 1U) | dim3(128U, 1U, 1U)",
                           "gpu_x | gpu_y", 32, 2}});
  REQUIRE(s.includes.size() == 2);
  CHECK(s.includes[0].target == "rt_nonfinite.h");
  CHECK_FALSE(s.includes[0].is_system);
  CHECK(at(src, s.includes[1].span) == "#include \"myfun.h\"");
  CHECK(at(src, s.functions[1].signature) ==
        "static __global__ __launch_bounds__(512, 1) void myfun_kernel1(const real_T *x, real_T *y)");
  CHECK(at(src, s.functions[1].params_span) == "const real_T *x, real_T *y");
  CHECK(at(src, s.functions[1].params[0].span) == "const real_T *x");
}

TEST_CASE("structure: R2019a+ style - array params, wrapped signatures, 2.x launches") {
  const std::string text =
      "// Include Files\n"
      "#include \"foo.h\"\n"
      "#include \"MWCudaDimUtility.hpp\"\n"
      "#include \"MWLaunchParametersUtilities.hpp\"\n"
      "#include <cmath>\n"
      "\n"
      "// Function Declarations\n"
      "static __global__ void foo_kernel1(const real_T x[1000000], real_T y[1000000]);\n"
      "\n"
      "static __global__ void foo_kernel2(const int32_T n, const real32_T x[], real32_T y[]);\n"
      "\n"
      "// Function Definitions\n"
      "//\n"
      "// Arguments    : dim3 blockArg\n"
      "//                dim3 gridArg\n"
      "//                const real_T x[1000000]\n"
      "//                real_T y[1000000]\n"
      "// Return Type  : void\n"
      "//\n"
      "static __global__\n"
      "    __launch_bounds__(1024, 1) void foo_kernel1(const real_T x[1000000],\n"
      "                                                real_T y[1000000])\n"
      "{\n"
      "  uint64_T threadId;\n"
      "  threadId = static_cast<uint64_T>(mwGetGlobalThreadIndex());\n"
      "  if (threadId < 1000000ULL) {\n"
      "    y[static_cast<int32_T>(threadId)] = x[static_cast<int32_T>(threadId)] * 2.0;\n"
      "  }\n"
      "}\n"
      "\n"
      "static __global__ __launch_bounds__(\n"
      "    1024, 1) void\n"
      "    foo_kernel2(const int32_T n,\n"
      "                const real32_T x[], real32_T y[])\n"
      "{\n"
      "  uint64_T gStride;\n"
      "  uint64_T gThreadId;\n"
      "  gThreadId = mwGetGlobalThreadIndexInXDimension();\n"
      "  gStride = mwGetTotalThreadsLaunched();\n"
      "  for (uint64_T idx{gThreadId}; idx <= static_cast<uint64_T>(n - 1); idx += gStride) {\n"
      "    y[idx] = x[idx];\n"
      "  }\n"
      "}\n"
      "\n"
      "void foo(const real_T x[1000000], real_T y[1000000], int32_T n)\n"
      "{\n"
      "  dim3 block;\n"
      "  dim3 grid;\n"
      "  real_T (*gpu_x)[1000000];\n"
      "  boolean_T validLaunchParams;\n"
      "  cudaMalloc(&gpu_x, 8000000ULL);\n"
      "  foo_kernel1<<<dim3(1954U, 1U, 1U),\n"
      "    dim3(512U, 1U, 1U)>>>(*gpu_x,\n"
      "                          *gpu_y);\n"
      "  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(n), &grid, &block,\n"
      "                                              1024U, 65535U);\n"
      "  if (validLaunchParams) {\n"
      "    foo_kernel2<<<grid, block>>>(\n"
      "        n, *(real32_T(*)[100]) & (*gpu_y)[0], &(*gpu_y)[k]);\n"
      "  }\n"
      "  for (int32_T k{0}; k < 4; k++) {\n"
      "    foo_kernel1<<<8160U, 256U>>>(*gpu_x, static_cast<int32_T>(n) / 2, (k + 1) * 224);\n"
      "  }\n"
      "}\n";
  SourceText src("foo.cu", text);
  Structure s = scan_structure(src);
  CHECK(problems_text(s) == "");
  check_functions(
      src, s,
      {{"global", "foo_kernel1", false, true, false, "void", "",
        "real_T|x|const|0|[1000000]|, real_T|y||0|[1000000]|", 8},
       {"global", "foo_kernel2", false, true, false, "void", "",
        "int32_T|n|const|0||, real32_T|x|const|0|[]|, real32_T|y||0|[]|", 10},
       {"global", "foo_kernel1", true, true, false, "void", "1024, 1",
        "real_T|x|const|0|[1000000]|, real_T|y||0|[1000000]|", 21},
       {"global", "foo_kernel2", true, true, false, "void", "1024, 1",
        "int32_T|n|const|0||, real32_T|x|const|0|[]|, real32_T|y||0|[]|", 33},
       {"host", "foo", true, false, false, "void", "",
        "real_T|x|const|0|[1000000]|, real_T|y||0|[1000000]|, int32_T|n||0||", 45}});
  check_launches(
      src, s,
      {{"foo_kernel1", "dim3(1954U, 1U, 1U) | dim3(512U, 1U, 1U)", "*gpu_x | *gpu_y", 52, 4},
       {"foo_kernel2", "grid | block", "n | *(real32_T(*)[100]) & (*gpu_y)[0] | &(*gpu_y)[k]", 58,
        4},
       {"foo_kernel1", "8160U | 256U", "*gpu_x | static_cast<int32_T>(n) / 2 | (k + 1) * 224", 62,
        4}});
  CHECK(at(src, s.launches[0].statement) ==
        "foo_kernel1<<<dim3(1954U, 1U, 1U),\n    dim3(512U, 1U, 1U)>>>(*gpu_x,\n"
        "                          *gpu_y);");
  CHECK(at(src, s.launches[0].config_spans[1]) == "dim3(512U, 1U, 1U)");
  CHECK(at(src, s.launches[1].arg_spans[1]) == "*(real32_T(*)[100]) & (*gpu_y)[0]");
  CHECK(at(src, s.functions[3].body).substr(0, 3) == "{\n ");
  REQUIRE(s.includes.size() == 4);
  CHECK(s.includes[3].target == "cmath");
  CHECK(s.includes[3].is_system);
}

TEST_CASE("structure: device helpers, overloads, __constant__ tables, emxArray by value") {
  const std::string text =
      "static __device__ real_T rt_hypotd_snf(real_T u0, real_T u1);\n"
      "static __inline__ __device__ int32_T threadGroupReduction(int32_T val, uint32_T lane,\n"
      "  uint32_T mask);\n"
      "static __device__ real32_T threadGroupReduction(real32_T val, uint32_T lane, uint32_T mask);\n"
      "static __global__ void k1(const emxArray_real32_T x, int32_T x_dim0, emxArray_real32_T *y);\n"
      "__constant__ real_T const_table[4] = { 1.0, 2.0,\n"
      "  3.0, 4.0 };\n"
      "static __device__ int32_T counter;\n"
      "__device__ __host__ inline real_T twice(real_T v) { return 2.0 * v; }\n"
      "static __inline__ __device__ int32_T threadGroupReduction(int32_T val, uint32_T lane,\n"
      "  uint32_T mask)\n"
      "{\n"
      "  for (uint32_T offset{16U}; offset > 0U; offset /= 2U) {\n"
      "    val += __shfl_down_sync(mask, val, offset);\n"
      "  }\n"
      "  return val;\n"
      "}\n"
      "__forceinline__ __device__ real_T *pick(real_T **a, real_T &r, unsigned int n, long long,\n"
      "  real_T *, const real_T);\n";
  SourceText src("dev.cu", text);
  Structure s = scan_structure(src);
  CHECK(problems_text(s) == "");
  check_functions(
      src, s,
      {{"device", "rt_hypotd_snf", false, true, false, "real_T", "",
        "real_T|u0||0||, real_T|u1||0||", 1},
       {"device", "threadGroupReduction", false, true, true, "int32_T", "",
        "int32_T|val||0||, uint32_T|lane||0||, uint32_T|mask||0||", 2},
       {"device", "threadGroupReduction", false, true, false, "real32_T", "",
        "real32_T|val||0||, uint32_T|lane||0||, uint32_T|mask||0||", 4},
       {"global", "k1", false, true, false, "void", "",
        "emxArray_real32_T|x|const|0||, int32_T|x_dim0||0||, emxArray_real32_T|y||1||", 5},
       {"host_device", "twice", true, false, true, "real_T", "", "real_T|v||0||", 9},
       {"device", "threadGroupReduction", true, true, true, "int32_T", "",
        "int32_T|val||0||, uint32_T|lane||0||, uint32_T|mask||0||", 10},
       {"device", "pick", false, false, true, "real_T *", "",
        "real_T|a||2||, real_T|r||0||&, unsigned int|n||0||, long long|||0||, real_T|||1||, "
        "real_T||const|0||",
        18}});
  REQUIRE(s.globals.size() == 2);
  CHECK(s.globals[0].qualifier == "__constant__");
  CHECK(s.globals[0].type == "real_T");
  CHECK(s.globals[0].name == "const_table");
  CHECK(s.globals[0].is_array);
  CHECK(s.globals[0].array_extent == "4");
  CHECK_FALSE(s.globals[0].is_static);
  CHECK(at(src, s.globals[0].decl) ==
        "__constant__ real_T const_table[4] = { 1.0, 2.0,\n  3.0, 4.0 };");
  CHECK(s.globals[1].qualifier == "__device__");
  CHECK(s.globals[1].name == "counter");
  CHECK(s.globals[1].type == "int32_T");
  CHECK(s.globals[1].is_static);
  CHECK_FALSE(s.globals[1].is_array);
}

TEST_CASE("structure: R2023b+ coder::gpu_array parameters - a literal template argument is not a call") {
  const std::string text =
      "static __global__ __launch_bounds__(1024, 1) void k1(const coder::\n"
      "  gpu_array<real_T, 2> x, coder::gpu_array<real_T, 2> y, const int32_T n)\n"
      "{\n}\n"
      "real_T table(3, 4);\n";
  SourceText src("ga.cu", text);
  Structure s = scan_structure(src);
  CHECK(problems_text(s) == "");
  check_functions(src, s,
                  {{"global", "k1", true, true, false, "void", "1024, 1",
                    "coder::gpu_array<real_T, 2>|x|const|0||, coder::gpu_array<real_T, 2>|y||0||, "
                    "int32_T|n|const|0||",
                    1}});
}

TEST_CASE("structure: S-function chart - extern \"C\", #ifdef sections, chartInstance args") {
  const std::string text =
      "#ifdef __cplusplus\n"
      "extern \"C\" {\n"
      "#endif\n"
      "\n"
      "typedef struct {\n"
      "  real_T (*c6_gpu_x)[256];\n"
      "  real_T *c6_gpu_y;\n"
      "} SFc6_modelInstanceStruct;\n"
      "typedef struct tag_emx emxArray_real_T;\n"
      "struct c6_tag { int32_T a; };\n"
      "\n"
      "static __global__ void c6_eML_blk_kernel_kernel11(const real_T x[256], real_T *y);\n"
      "static void c6_sf_gateway(SFc6_modelInstanceStruct *chartInstance);\n"
      "\n"
      "#if defined(MATLAB_MEX_FILE)\n"
      "static void mdl_start_c6(SFc6_modelInstanceStruct *chartInstance)\n"
      "{\n"
      "  cudaMalloc(&chartInstance->c6_gpu_y, 8ULL);\n"
      "}\n"
      "#endif\n"
      "\n"
      "static void c6_sf_gateway(SFc6_modelInstanceStruct *chartInstance)\n"
      "{\n"
      "  c6_eML_blk_kernel_kernel11<<<dim3(1U, 1U, 1U), dim3(256U, 1U, 1U)>>>\n"
      "    (*chartInstance->c6_gpu_x, chartInstance->c6_gpu_y);\n"
      "}\n"
      "\n"
      "#ifdef __cplusplus\n"
      "}\n"
      "#endif\n"
      "extern \"C\" void mexFunction(int32_T nlhs, mxArray *plhs[], int32_T nrhs,\n"
      "                             const mxArray *prhs[]);\n";
  SourceText src("c6_chart.cu", text);
  Structure s = scan_structure(src);
  CHECK(problems_text(s) == "");
  check_functions(
      src, s,
      {{"global", "c6_eML_blk_kernel_kernel11", false, true, false, "void", "",
        "real_T|x|const|0|[256]|, real_T|y||1||", 12},
       {"host", "c6_sf_gateway", false, true, false, "void", "",
        "SFc6_modelInstanceStruct|chartInstance||1||", 13},
       {"host", "mdl_start_c6", true, true, false, "void", "",
        "SFc6_modelInstanceStruct|chartInstance||1||", 16},
       {"host", "c6_sf_gateway", true, true, false, "void", "",
        "SFc6_modelInstanceStruct|chartInstance||1||", 22},
       {"host", "mexFunction", false, false, false, "void", "",
        "int32_T|nlhs||0||, mxArray|plhs||1|[]|, int32_T|nrhs||0||, mxArray|prhs|const|1|[]|",
        31}});
  for (std::size_t i = 0; i < s.functions.size(); ++i) CHECK(s.functions[i].is_extern_c);
  check_launches(src, s,
                 {{"c6_eML_blk_kernel_kernel11", "dim3(1U, 1U, 1U) | dim3(256U, 1U, 1U)",
                   "*chartInstance->c6_gpu_x | chartInstance->c6_gpu_y", 24, 3}});
  REQUIRE(s.types.size() == 2);
  CHECK(s.types[0].name == "SFc6_modelInstanceStruct");
  CHECK(at(src, s.types[0].decl).substr(0, 16) == "typedef struct {");
  CHECK(src.bytes()[s.types[0].decl.end - 1] == ';');
  CHECK(s.types[1].name == "c6_tag");
  CHECK(at(src, s.types[1].decl) == "struct c6_tag { int32_T a; };");
  CHECK(s.globals.empty());
}

TEST_CASE("structure: MEX SD-> args, CUDACHECK #defines in bodies, namespaces") {
  const std::string text =
      "namespace coder {\n"
      "static __global__ void k(const real_T x[10], real_T y[10]);\n"
      "}\n"
      "#define CUDACHECK(errCall) checkCudaError(errCall, __FILE__, __LINE__)\n"
      "void b_fun(fooStackData *SD, const emlrtStack *sp)\n"
      "{\n"
      "#define CUDACHECK(errCall) checkCudaError(errCall, __FILE__, __LINE__)\n"
      "  CUDACHECK(cudaMemcpy(*gpu_x, &SD->f0.x[0], 80ULL, cudaMemcpyHostToDevice));\n"
      "  k<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(*gpu_x, SD->f0.y);\n"
      "  CUDACHECK(cudaGetLastError());\n"
      "#undef CUDACHECK\n"
      "}\n";
  SourceText src("fun.cu", text);
  Structure s = scan_structure(src);
  CHECK(problems_text(s) == "");
  check_functions(src, s,
                  {{"global", "k", false, true, false, "void", "",
                    "real_T|x|const|0|[10]|, real_T|y||0|[10]|", 2},
                   {"host", "b_fun", true, false, false, "void", "",
                    "fooStackData|SD||1||, emlrtStack|sp|const|1||", 5}});
  CHECK_FALSE(s.functions[0].is_extern_c);
  check_launches(src, s,
                 {{"k", "dim3(1U, 1U, 1U) | dim3(32U, 1U, 1U)", "*gpu_x | SD->f0.y", 9, 1}});
}

TEST_CASE("structure: near misses are not functions, globals or launches") {
  const std::string text =
      "#define MAX(a, b) ((a) > (b) ? (a) : (b))\n"
      "#define LAUNCH k<<<1, 1>>>(x);\n"
      "MW_DECLARE_HELPER(foo)\n"
      "static real_T (*x_gpu_clone)[100];\n"
      "static boolean_T gpuConstsCopied_foo = false;\n"
      "static void (*callback)(int32_T);\n"
      "typedef int32_T (*fn_t)(int32_T);\n"
      "REGISTER(a, 2);\n"
      "Foo global_object(1, 2);\n"
      "/* static __global__ void commented(dim3 blockArg); */\n"
      "// void also_commented(int x);\n"
      "const char *s = \"void f(int x);\";\n"
      "static void real(void)\n"
      "{\n"
      "  if (a) {\n"
      "    helper(x, y);\n"
      "  }\n"
      "  while (cond(z)) {\n"
      "  }\n"
      "  n = sizeof(real_T);\n"
      "  z = x << 2 >> 1;\n"
      "  printf(\"k<<<1,1>>>(x);\");\n"
      "}\n"
      "int32_T v = (int32_T)call(3);\n";
  SourceText src("near.cu", text);
  Structure s = scan_structure(src);
  CHECK(problems_text(s) == "");
  check_functions(src, s, {{"host", "real", true, true, false, "void", "", "", 13}});
  CHECK(s.launches.empty());
  CHECK(s.globals.empty());
  CHECK(s.types.empty());
}

TEST_CASE("structure: problems are located and the scan goes on") {
  struct Case {
    std::string text;
    std::string problems;
    std::size_t functions;
    std::size_t launches;
  };
  const Case cases[] = {
      {"void f(void)\n{\n  g(1;\n}\nvoid h(void) {}\n",
       "p.cu:3:4: error[GC2CL-E101] rule engine/scan: unbalanced '(' opened at 3:4 is not closed "
       "before '}' at 4:1\n  hint: expected ')'\n",
       2, 0},
      {"void f(void)\n{\n}\n}\nvoid h(void) {}\n",
       "p.cu:4:1: error[GC2CL-E102] rule engine/scan: unbalanced '}': no open bracket to close\n"
       "  hint: a bracket is missing earlier, or this one is extra\n",
       2, 0},
      {"void f(void)\n{\n  k<<<1, 2>>>(a, b)\n  x = 1;\n}\n",
       "p.cu:3:19: error[GC2CL-E103] rule engine/scan: launch of 'k' is not terminated by ';'\n"
       "  hint: add ';' after the argument list\n",
       1, 1},
      {"void f(void)\n{\n  k<<<1, 2>>>;\n}\n",
       "p.cu:3:11: error[GC2CL-E103] rule engine/scan: launch of 'k' has no argument list after "
       "'>>>'\n  hint: a launch is written NAME<<<grid, block>>>(args);\n",
       1, 0},
      {"void f(void)\n{\n  k<<<1, 2;\n}\n",
       "p.cu:3:4: error[GC2CL-E105] rule engine/scan: launch of 'k': '<<<' is not closed by '>>>'\n"
       "  hint: a launch is written NAME<<<grid, block>>>(args);\n",
       1, 0},
      {"void f(void) {}\n/* never closed\nvoid g(void) {}\n",
       "p.cu:2:1: error[GC2CL-E104] rule engine/scan: unterminated block comment\n"
       "  hint: everything after it is treated as part of it\n",
       1, 0},
      {"void f(void) {\n  s = \"open;\n}\n",
       "p.cu:2:7: error[GC2CL-E104] rule engine/scan: unterminated string literal\n"
       "  hint: everything after it is treated as part of it\n",
       1, 0},
      {"void f(void) {\n  if (a) {\n",
       "p.cu:1:14: error[GC2CL-E101] rule engine/scan: unbalanced '{' opened at 1:14 is never "
       "closed\n  hint: expected '}' before the end of the file\n"
       "p.cu:2:10: error[GC2CL-E101] rule engine/scan: unbalanced '{' opened at 2:10 is never "
       "closed\n  hint: expected '}' before the end of the file\n",
       1, 0},
  };
  for (const Case& c : cases) {
    SourceText src("p.cu", c.text);
    Structure s = scan_structure(src);
    INFO("input:\n" << c.text);
    CHECK(problems_text(s) == c.problems);
    CHECK(s.functions.size() == c.functions);
    CHECK(s.launches.size() == c.launches);
  }
}

TEST_CASE("structure: hostile input neither crashes nor loops") {
  SECTION("a 10 MB line") {
    std::string text = "void f(void) { x = ";
    text.append(10u << 20, 'a');
    text += "; k<<<1, 1>>>(y); }\n";
    Structure s = scan_structure(SourceText("long.cu", text));
    CHECK(s.functions.size() == 1);
    CHECK(s.launches.size() == 1);
    CHECK(s.problems.empty());
  }
  SECTION("binary junk") {
    std::string text;
    std::uint32_t state = 12345;
    for (int i = 0; i < (1 << 20); ++i) {
      state = state * 1103515245u + 12345u;
      text += static_cast<char>(state >> 24);
    }
    Structure s = scan_structure(SourceText("junk.bin", text));
    CHECK(s.problems.size() <= 51);
  }
  SECTION("100k nested brackets of every kind") {
    std::string text = "void f(void) {";
    for (int i = 0; i < 100000; ++i) text += "([{";
    for (int i = 0; i < 100000; ++i) text += "}])";
    text += " k<<<(((1))), 2>>>(a); }\n";
    Structure s = scan_structure(SourceText("deep.cu", text));
    CHECK(s.problems.empty());
    CHECK(s.functions.size() == 1);
    CHECK(s.launches.size() == 1);
    std::string unclosed = "void f(void) {";
    for (int i = 0; i < 100000; ++i) unclosed += "((";
    Structure u = scan_structure(SourceText("deep2.cu", unclosed));
    CHECK(u.problems.size() == 51);  // capped: 50 + "too many problems"
    CHECK(u.problems.back().code == "GC2CL-E100");
  }
}

TEST_CASE("structure: shapes that would be quadratic in a naive scan stay linear") {
  struct Case {
    const char* name;
    std::string text;
  };
  std::string initialisers = "int a[] = ";
  for (int i = 0; i < 200000; ++i) initialisers += "{}";
  std::string namespaces;
  for (int i = 0; i < 100000; ++i) namespaces += "namespace n {";
  for (int i = 0; i < 100000; ++i) namespaces += "extern int x;";
  std::string strays(1000000, ')');
  std::string chevrons;
  for (int i = 0; i < 100000; ++i) chevrons += "k<<<a, b, c, d, e, f, g, h ";
  std::string casts = "void f(void) { k<<<1, 1>>>(";
  for (int i = 0; i < 100000; ++i) casts += "static_cast<int>(x) < y, ";
  casts += "z); }";
  const Case cases[] = {{"initialiser braces", initialisers},
                        {"nested namespaces", namespaces},
                        {"stray closers", strays},
                        {"unclosed launches", chevrons},
                        {"long argument list", casts}};
  for (const Case& c : cases) {
    // Quadratic paths would show as a CTest timeout; the test itself asserts behaviour only.
    Structure s = scan_structure(SourceText("q.cu", c.text));
    INFO(c.name << ": " << s.problems.size() << " problems");
    CHECK(s.problems.size() <= 51);
  }
}

TEST_CASE("structure: split_top_level") {
  struct Case {
    std::string text;
    std::string parts;  // joined with " | "
  };
  const Case cases[] = {
      {"a, b", "a | b"},
      {"", ""},
      {"  \n ", ""},
      {"x", "x"},
      {"f(a, b), c[1, 2], {d, e}", "f(a, b) | c[1, 2] | {d, e}"},
      {"static_cast<int32_T>(n) / 2, (k + 1) * 224", "static_cast<int32_T>(n) / 2 | (k + 1) * 224"},
      {"reinterpret_cast<pair<int, int> *>(p), q", "reinterpret_cast<pair<int, int> *>(p) | q"},
      {"a < b, c > d", "a < b | c > d"},
      {"x << 2, y >> 1", "x << 2 | y >> 1"},
      {"*(real_T(*)[100])&(*gpu_y)[k * 100],\n  *gpu_x", "*(real_T(*)[100])&(*gpu_y)[k * 100] | *gpu_x"},
      {"a,,b", "a |  | b"},
      {" dim3(1U, 1U, 1U),\n    dim3(32U, 1U, 1U) ", "dim3(1U, 1U, 1U) | dim3(32U, 1U, 1U)"},
  };
  for (const Case& c : cases) {
    std::vector<Span> spans = split_top_level(c.text, Span{0, c.text.size()});
    std::string actual;
    for (std::size_t i = 0; i < spans.size(); ++i)
      actual += (i ? " | " : "") + c.text.substr(spans[i].begin, spans[i].size());
    INFO("input: " << c.text << "\nactual: " << actual);
    CHECK(actual == c.parts);
  }
  // Spans index the enclosing text.
  std::string outer = "k(a, b)";
  std::vector<Span> spans = split_top_level(outer, Span{2, 6});
  REQUIRE(spans.size() == 2);
  CHECK(spans[0].begin == 2);
  CHECK(spans[1].begin == 5);
}

}  // namespace
}  // namespace gc2cl

namespace gc2cl {
namespace {

TEST_CASE("structure: rarer declaration shapes") {
  const std::string text =
      "static __global__ void __launch_bounds__(256, 1) ab_fn_ker(real_T * __restrict__ y);\n"
      "template <typename T, int N>\n"
      "__global__ void tk(T *x, const T v = T(0)) { x[0] = v; }\n"
      "static real_T *pick(void);\n"
      "int32_T vsum(int32_T n, ...);\n"
      "void apply(void (*fn)(int32_T), real_T (*rows)[4]);\n"
      "#if defined(A)\n"
      "void alt(int32_T a)\n"
      "#else\n"
      "void alt(int64_T a)\n"
      "#endif\n"
      "{\n"
      "}\n"
      "static __device__ __attribute__((noinline)) real_T slow(real_T x) __attribute__((pure));\n"
      "namespace a::b {\n"
      "extern __shared__ real32_T dyn[];\n"
      "static __constant__ real_T grid_tbl[3][4];\n"
      "}\n"
      "typedef struct emxArray_real_T {\n"
      "  real_T *data;\n"
      "} emxArray_real_T;\n"
      "typedef enum { Fast = 1, Slow = 2 } Mode, *PMode;\n"
      "[[nodiscard]] static real_T coder::internal::norm(const real_T x[3]);\n"
      "void host(void)\n"
      "{\n"
      "  tk<real_T, 4><<<grid, block>>>(/* out */ gpu_x, // value\n"
      "    2.0);\n"
      "  ab_fn_ker<<<dim3(1U, /* y */ 1U, 1U),\n"
      "    dim3(256U, 1U, 1U)>>>\n"
      "    (gpu_y);\n"
      "}\n";
  SourceText src("rare.cu", text);
  Structure s = scan_structure(src);
  CHECK(problems_text(s) == "");
  check_functions(
      src, s,
      {{"global", "ab_fn_ker", false, true, false, "void", "256, 1", "real_T|y||1||", 1},
       {"global", "tk", true, false, false, "void", "", "T|x||1||, T|v|const|0||", 3},
       {"host", "pick", false, true, false, "real_T *", "", "", 4},
       {"host", "vsum", false, false, false, "int32_T", "", "int32_T|n||0||, ...|||0||", 5},
       {"host", "apply", false, false, false, "void", "",
        "void(*)(int32_T)|fn||1||, real_T(*)|rows||1|[4]|", 6},
       {"host", "alt", true, false, false, "void", "", "int64_T|a||0||", 10},
       {"device", "slow", false, true, false, "real_T", "", "real_T|x||0||", 14},
       {"host", "norm", false, true, false, "real_T", "", "real_T|x|const|0|[3]|", 23},
       {"host", "host", true, false, false, "void", "", "", 24}});
  REQUIRE(s.globals.size() == 2);
  CHECK(s.globals[0].qualifier == "__shared__");
  CHECK(s.globals[0].name == "dyn");
  CHECK(s.globals[0].is_array);
  CHECK(s.globals[0].array_extent == "");
  CHECK(s.globals[1].qualifier == "__constant__");
  CHECK(s.globals[1].name == "grid_tbl");
  CHECK(s.globals[1].array_extent == "3][4");
  REQUIRE(s.types.size() == 2);
  CHECK(s.types[0].name == "emxArray_real_T");
  CHECK(s.types[1].name == "Mode");
  check_launches(src, s,
                 {{"tk", "grid | block", "gpu_x | 2.0", 26, 8},
                  {"ab_fn_ker", "dim3(1U, 1U, 1U) | dim3(256U, 1U, 1U)", "gpu_y", 28, 8}});
  CHECK(at(src, s.launches[0].statement).substr(0, 16) == "tk<real_T, 4><<<");
}

}  // namespace
}  // namespace gc2cl

namespace gc2cl {
namespace {

TEST_CASE("structure: file-scope near misses, one per line of the table") {
  const char* const cases[] = {
      "if (a) { b(); }\n",
      "while (x) {}\n",
      "switch (k) { case 1: break; }\n",
      "for (;;) {}\n",
      "return f(x);\n",
      "x = sizeof(int);\n",
      "#define F(x) void f(x) {}\n",
      "#define K static __global__ void k(int n);\n",
      "FOO(bar)\n",
      "FOO(bar);\n",
      "a.b(c);\n",
      "p->f(x);\n",
      "int v = g(1);\n",
      "static real_T (*gpu_clone)[100];\n",
      "typedef void (*cb_t)(int);\n",
      "typedef int fn_t(int);\n",
      "/* void f(int x) {} */\n",
      "// static __global__ void k(dim3 blockArg);\n",
      "const char* s = \"void f(int);\";\n",
      "Foo obj(1, 2);\n",
      "dim3 grid(1U, 1U, 1U);\n",
      "static boolean_T gpuConstsCopied_foo = false;\n",
      "x = (y)(z);\n",
      "*p = f(q);\n",
  };
  for (const char* text : cases) {
    SourceText src("near.cu", text);
    Structure s = scan_structure(src);
    std::string found;
    for (const Function& f : s.functions) found += f.name + " ";
    INFO("input: " << text << "found functions: " << found);
    CHECK(s.functions.empty());
    CHECK(s.launches.empty());
    CHECK(s.globals.empty());
    CHECK(s.problems.empty());
  }
}

TEST_CASE("structure: random mutations keep every span inside the text") {
  const std::string seed =
      "#include \"a.h\"\n"
      "static __global__ __launch_bounds__(1024, 1) void k(const real_T x[100],\n"
      "  real_T *y, const int32_T n)\n"
      "{\n  y[0] = x[static_cast<int32_T>(n)]; /* c */ // d\n  s = \"q\\\"\"; c = '\\'';\n}\n"
      "typedef struct { real_T *data; } emx;\n"
      "__constant__ real_T t[2] = {1.0, 2.0};\n"
      "void h(void)\n{\n  k<<<dim3(1U, 1U, 1U),\n    dim3(32U, 1U, 1U)>>>\n    (*gpu_x, gpu_y, n);\n}\n";
  const char alphabet[] = "(){}[]<>;,\"'/*\\#\n xk:";
  std::uint32_t state = 42;
  auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  std::size_t launches_seen = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string text = seed;
    int edits = 1 + static_cast<int>(next() % 4);
    for (int e = 0; e < edits; ++e) {
      std::size_t pos = next() % (text.size() + 1);
      if (next() % 2 == 0 && pos < text.size())
        text.erase(pos, 1);
      else
        text.insert(pos, 1, alphabet[next() % (sizeof alphabet - 1)]);
    }
    SourceText src("m.cu", text);
    Structure s = scan_structure(src);
    const std::size_t n = text.size();
    auto inside = [&](Span sp) { return sp.begin <= sp.end && sp.end <= n; };
    bool ok = true;
    for (const Function& f : s.functions) {
      ok = ok && inside(f.decl) && inside(f.name_span) && inside(f.params_span) &&
           inside(f.signature) && inside(f.body) && !f.name.empty();
      ok = ok && f.decl.begin <= f.name_span.begin && f.name_span.end <= f.decl.end;
      for (const Param& p : f.params)
        ok = ok && (p.span.empty() || (p.span.begin >= f.params_span.begin &&
                                       p.span.end <= f.params_span.end));
    }
    for (const Launch& l : s.launches) {
      ok = ok && inside(l.statement) && l.name_span.begin == l.statement.begin;
      for (Span sp : l.config_spans) ok = ok && inside(sp) && sp.end <= l.statement.end;
      for (Span sp : l.arg_spans) ok = ok && inside(sp) && sp.end <= l.statement.end;
      ok = ok && l.enclosing_function < static_cast<int>(s.functions.size());
    }
    for (const Diagnostic& d : s.problems)
      ok = ok && d.line >= 1 && static_cast<std::size_t>(d.line) <= src.line_count();
    launches_seen += s.launches.size();
    INFO("round " << round << " input:\n" << text);
    REQUIRE(ok);
  }
  CHECK(launches_seen > 1000);  // most mutations leave the launch recognisable
}

}  // namespace
}  // namespace gc2cl

namespace gc2cl {
namespace {

// The GPU-Coder-style exports in the repository: whatever their authors change, every kernel
// definition has its prototype, every launch names a kernel of its file and nothing is reported.
TEST_CASE("structure: the repository's GPU Coder exports scan cleanly") {
  namespace fs = std::filesystem;
  const fs::path root = GC2CL_SOURCE_ROOT;
  std::vector<fs::path> files;
  for (const char* dir : {"frenet_case/gpucoder_export", "examples/cmake_project/export"}) {
    if (!fs::exists(root / dir)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".cu" || ext == ".h" || ext == ".hpp"))
        files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::size_t kernels = 0, launches = 0;
  for (const fs::path& path : files) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SourceText src(path.string(), bytes);
    Structure s = scan_structure(src);
    INFO("file " << path.string());
    CHECK(problems_text(s) == "");
    std::set<std::string> prototypes, definitions;
    for (const Function& f : s.functions) {
      if (f.kind != FunctionKind::Global) continue;
      (f.is_definition ? definitions : prototypes).insert(f.name);
      if (f.is_definition) {
        ++kernels;
        CHECK(f.is_static);
        CHECK(!f.launch_bounds.empty());
        for (const Param& p : f.params) CHECK(!p.name.empty());
      }
    }
    for (const std::string& k : definitions) CHECK(prototypes.count(k) == 1);
    for (const Launch& l : s.launches) {
      ++launches;
      CHECK(definitions.count(l.kernel) == 1);
      CHECK(l.config.size() == 2);
      CHECK(l.enclosing_function >= 0);
    }
  }
  WARN(files.size() << " export files, " << kernels << " kernels, " << launches << " launches");
}

}  // namespace
}  // namespace gc2cl
