// Unit tests of the translator's generators: target profiles, type mapping, argument packing,
// launch layout, the CUDA split (signatures, reqd_work_group_size, launches, diagnostics), the
// kernel downgrade after the rule phases and the build files.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "cuda_split.h"
#include "structure.h"
#include "target_profile.h"
#include "translate/arg_packing.h"
#include "translate/build_files.h"
#include "translate/build_isolation.h"
#include "translate/kernel_plan.h"
#include "translate/kernel_status.h"
#include "translate/launch_call.h"
#include "translate/split_for_test.h"
#include "translate/type_map.h"

using namespace gc2cl;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = std::string("/tmp/gc2cl_translate_test_") + name;
  std::ofstream(path) << text;
  return path;
}

const char* k_two_kernels = R"(#include "rtwtypes.h"
static __global__ void k1(const real_T x[8], const int32_T n, real_T y[8]);
static __global__ void k2(real_T y[8]);
static __global__ __launch_bounds__(32, 1) void k1(const real_T x[8], const int32_T n,
  real_T y[8])
{
  y[0] = x[0] + static_cast<real_T>(n);
}
static __global__ __launch_bounds__(1024, 1) void k2(real_T y[8])
{
  y[0] = 0.0;
}
void host(real_T (*gpu_x)[8], real_T (*gpu_y)[8], int32_T n, dim3 grid, dim3 block)
{
  k1<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>(*gpu_x, n, *gpu_y);
  k1<<<1U, 32U>>>(*gpu_x, n,
    *gpu_y);
  k2<<<grid, block>>>(*gpu_y);
}
)";

}  // namespace

TEST_CASE("shipped target profiles load", "[target]") {
  for (const char* name : {"pocl-cpu", "kalray-mppa-coolidge2", "opencl-1.2-embedded"}) {
    TargetLoadResult r = load_target_profile(std::string(GC2CL_SOURCE_ROOT) + "/rulesets/targets/" +
                                             name + ".yaml");
    INFO(name);
    REQUIRE(r.ok);
    CHECK(r.profile.name == name);
  }
  TargetLoadResult k = load_target_profile(std::string(GC2CL_SOURCE_ROOT) +
                                           "/rulesets/targets/kalray-mppa-coolidge2.yaml");
  CHECK(k.profile.packing == PackingPolicy::Always);
  CHECK(k.profile.max_parameter_size == 256);
  CHECK(!k.profile.fp64);
  CHECK(k.profile.build_system == "kalray-make");
}

TEST_CASE("FMA contraction: off unless the target allows it", "[target]") {
  const std::string cu =
      "static __global__ void axpy_kernel(const double x[], double a, double y[]) {\n"
      "  y[threadIdx.x] = a * x[threadIdx.x] + y[threadIdx.x];\n}\n";
  for (const char* name : {"pocl-cpu", "kalray-mppa-coolidge2", "opencl-1.2-embedded"}) {
    INFO(name);
    TargetLoadResult r = load_target_profile(std::string(GC2CL_SOURCE_ROOT) + "/rulesets/targets/" +
                                             name + ".yaml");
    REQUIRE(r.ok);
    CHECK_FALSE(r.profile.fp_contract);
    const std::string cl = split(cu, name).device;
    CHECK(cl.find("#pragma OPENCL FP_CONTRACT OFF\n#include \"gc2cl_device.h\"") != std::string::npos);
  }
  SourceText src("t.cu", cu);
  SplitOptions opt;
  opt.relative_path = "t.cu";
  opt.cl_file = "t.cl";
  TargetLoadResult t = load_target_profile(std::string(GC2CL_SOURCE_ROOT) + "/tests/verify/targets/pocl-cpu-fp-contract.yaml");
  REQUIRE(t.ok);
  CHECK(t.profile.fp_contract);
  opt.target = t.profile;
  const std::string cl = render_pieces(src, split_cuda_tu(src, scan_structure(src), opt).device);
  CHECK(cl.find("FP_CONTRACT") == std::string::npos);
  CHECK(cl.find("__kernel") != std::string::npos);
}

TEST_CASE("target profile errors name file:line of the key", "[target]") {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"name: x\npacking: sometimes\n",
       "bad.yaml:2:10: error[GC2CL-E030] rule target-profile: unknown packing policy 'sometimes'"},
      {"name: x\nmax_args: 3\n",
       "bad.yaml:2:1: error[GC2CL-E030] rule target-profile: unknown key 'max_args' in target profile"},
      {"name: x\nmax_parameter_size: -4\n",
       "bad.yaml:2:21: error[GC2CL-E030] rule target-profile: 'max_parameter_size' must be a "
       "non-negative integer"},
      {"name: x\nfp64: maybe\n",
       "bad.yaml:2:7: error[GC2CL-E030] rule target-profile: 'fp64' must be true or false"},
      {"description: no name\n",
       "bad.yaml:1:1: error[GC2CL-E030] rule target-profile: target profile has no 'name'"},
  };
  for (const Case& c : cases) {
    const std::string path = write_temp("bad.yaml", c.text);
    TargetLoadResult r = load_target_profile(path);
    REQUIRE(!r.ok);
    std::string got = format_diagnostic(r.errors.front());
    got = got.substr(got.find("bad.yaml"));
    got = got.substr(0, got.find('\n'));
    CHECK(got == c.expected);
  }
}

TEST_CASE("scalar types at the kernel boundary", "[types]") {
  struct Case {
    const char* cuda;
    const char* cl;
    int bytes;
  };
  const Case cases[] = {{"boolean_T", "uchar", 1}, {"bool", "uchar", 1},
                        {"real_T", "real_T", 8},   {"long long", "long", 8},
                        {"unsigned long long", "ulong", 8}, {"size_t", "ulong", 8},
                        {"int32_T", "int32_T", 4}, {"unsigned int", "unsigned int", 4},
                        {"signed char", "char", 1}, {"real32_T", "real32_T", 4}};
  for (const Case& c : cases) {
    INFO(c.cuda);
    CHECK(cl_boundary_type(c.cuda) == c.cl);
    CHECK(classify_scalar(c.cuda).bytes == c.bytes);
  }
  CHECK(classify_scalar("emxArray_real_T").cls == ScalarClass::NotScalar);
  CHECK(host_scalar_arg_type("boolean_T", classify_scalar("boolean_T")) == "unsigned char");
  CHECK(host_scalar_arg_type("size_t", classify_scalar("size_t")) == "std::uint64_t");
}

TEST_CASE("packed structs: sorted by size, explicit tail padding, size checks", "[packing]") {
  const PackedLayout l = layout_packed_struct(
      "k_args", {{"flag", classify_scalar("boolean_T")}, {"n", classify_scalar("int32_T")},
                 {"g", classify_scalar("real_T")}, {"s", classify_scalar("int16_T")}});
  REQUIRE(l.members.size() == 5);
  CHECK(l.members[0].name == "g");
  CHECK(l.members[1].name == "n");
  CHECK(l.members[2].name == "s");
  CHECK(l.members[3].name == "flag");
  CHECK(l.members[4].is_padding);
  CHECK(l.members[4].bytes == 1);
  CHECK(l.size == 16);
  CHECK(packed_struct_cpp(l) ==
        "struct k_args {\n  double g;\n  std::int32_t n;\n  std::int16_t s;\n  std::uint8_t flag;\n"
        "  std::uint8_t gc2cl_pad0[1];\n};\n"
        "static_assert(sizeof(k_args) == 16, \"k_args must match its OpenCL twin\");\n");
  CHECK(packed_struct_cl(l).find("typedef char k_args_size_check[(sizeof(k_args) == 16) ? 1 : -1];") !=
        std::string::npos);
  TargetProfile never;
  TargetProfile always;
  always.packing = PackingPolicy::Always;
  TargetProfile over;
  over.packing = PackingPolicy::OverLimit;
  over.max_parameter_size = 64;
  CHECK(!should_pack(never, 3, 5, 100));
  CHECK(should_pack(always, 1, 2, 16));
  CHECK(!should_pack(always, 0, 2, 16));
  CHECK(!should_pack(over, 3, 5, 64));
  CHECK(should_pack(over, 3, 5, 65));
}

TEST_CASE("literal launch blocks", "[launch]") {
  CHECK(literal_block("dim3(32U, 1U, 1U)") == "32, 1, 1");
  CHECK(literal_block("dim3(32U, 32U, 1U)") == "32, 32, 1");
  CHECK(literal_block("256U") == "256, 1, 1");
  CHECK(literal_block("dim3(64U)") == "64, 1, 1");
  CHECK(literal_block("block") == "");
  CHECK(literal_block("dim3(n, 1U, 1U)") == "");
}

TEST_CASE("launch layout keeps the statement's line count when it fits", "[launch]") {
  CHECK(layout_chunks({"a(", "b,", "c);"}, "  ", 1, 0) == "a( b, c);");
  CHECK(layout_chunks({"a(", "b,", "c);"}, "  ", 3, 0) == "a(\n  b,\n  c);");
  CHECK(layout_chunks({"a(", "c);"}, "  ", 3, 0) == "a(\n\n  c);");
}

TEST_CASE("split: signatures, reqd_work_group_size only for agreeing literal launches", "[split]") {
  const Split s = split(k_two_kernels);
  REQUIRE(s.result.kernels.size() == 2);
  CHECK(s.device.find("__kernel __attribute__((reqd_work_group_size(32, 1, 1)))\nvoid k1("
                      "__global const real_T *x, const int32_T n, __global real_T *y)") !=
        std::string::npos);
  CHECK(s.device.find("__kernel void k2(__global real_T *y)") != std::string::npos);
  CHECK(s.device.find("__global__") == std::string::npos);
  CHECK(s.host.find("__global__") == std::string::npos);
  CHECK(s.host.find("static const gc2cl::ProgramRef gc2cl_program{\"t.cl\", nullptr};") !=
        std::string::npos);
  CHECK(s.host.find("gc2cl::launch(gc2cl_program, \"k1\", 1U, 32U, {gc2cl::global_arg(*gpu_x),\n"
                    "      gc2cl::scalar_arg<int32_T>(n), gc2cl::global_arg(*gpu_y)});") !=
        std::string::npos);
  CHECK(s.host.find("gc2cl::launch(gc2cl_program, \"k2\", grid, block, {gc2cl::global_arg(*gpu_y)});") !=
        std::string::npos);
  CHECK(s.host.find("#include \"opencl_helper.h\"\n#include \"rtwtypes.h\"") == 0);
  CHECK(s.result.kernels[0].status == "translated");
  CHECK(s.result.kernels[0].param_count == 3);
  CHECK(s.result.kernels[0].param_bytes == 20);
}

TEST_CASE("split: packing on the Kalray target", "[split][packing]") {
  const Split s = split(k_two_kernels, "kalray-mppa-coolidge2");
  CHECK(s.result.kernels[0].packed);
  CHECK(s.result.kernels[0].param_count == 3);
  CHECK(!s.result.kernels[1].packed);  // no scalars
  CHECK(s.device.find("void k1(__global const real_T *x, __global const k1_args *gc2cl_args, "
                      "__global real_T *y)\n{\n  const int32_T n = gc2cl_args->n;") != std::string::npos);
  CHECK(s.host.find("{ k1_args gc2cl_args_v{}; gc2cl_args_v.n = static_cast<int32_T>(n);") !=
        std::string::npos);
  CHECK(s.host.find("static_assert(sizeof(k1_args) == 4") != std::string::npos);
}

TEST_CASE("split: problems are reported with file:line and code", "[split]") {
  const Split s = split(R"(static __global__ __launch_bounds__(32, 1) void k(emxArray_real_T **x)
{
  (*x)->data[0] = 0.0;
}
void host(emxArray_real_T **x)
{
  k<<<1U, 32U>>>(x);
  missing<<<1U, 32U>>>(x);
}
)");
  REQUIRE(s.result.kernels.size() == 1);
  CHECK(s.result.kernels[0].status == "unsupported");
  CHECK(s.device.find("__kernel") == std::string::npos);
  std::vector<std::string> codes;
  for (const Diagnostic& d : s.result.diagnostics) codes.push_back(d.code + "@" + std::to_string(d.line));
  CHECK(codes == std::vector<std::string>{"GC2CL-W201@1", "GC2CL-W208@7", "GC2CL-E201@8"});
  CHECK(s.host.find("/* gc2cl: kernel k is not translated (see the report) */") != std::string::npos);
}

TEST_CASE("downgrade: a finding in a helper cuts the helper and its callers", "[status]") {
  const std::string cl = "int h(int v)\n{\n  return __shfl_down_sync(0, v, 1);\n}\n"
                         "__kernel void k1(__global int *y)\n{\n  y[0] = h(1);\n}\n"
                         "__kernel void k2(__global int *y)\n{\n  y[0] = 2;\n}\n";
  std::vector<DeviceFunctionRecord> functions(3);
  functions[0].name = "h";
  functions[0].first_line = 10;
  functions[0].last_line = 13;
  functions[1].name = "k1";
  functions[1].is_kernel = true;
  functions[1].first_line = 20;
  functions[1].last_line = 23;
  functions[1].uses = {"h"};
  functions[2].name = "k2";
  functions[2].is_kernel = true;
  functions[2].first_line = 30;
  functions[2].last_line = 33;
  std::vector<KernelRecord> kernels(2);
  kernels[0].name = "k1";
  kernels[0].status = "translated";
  kernels[1].name = "k2";
  kernels[1].status = "translated";
  Diagnostic d;
  d.code = "GC2CL-W221";
  d.severity = Severity::Warning;
  d.file = "t.cu";
  d.line = 12;
  d.message = "warp shuffle";
  Diagnostic capability = d;
  capability.code = "GC2CL-W401";
  capability.line = 31;
  const DowngradeResult r = downgrade_kernels({d, capability}, "t.cu", "t.cl", cl, functions, &kernels);
  CHECK(r.omitted == std::vector<std::string>{"h", "k1"});
  CHECK(kernels[0].status == "unsupported");
  CHECK(kernels[0].reason == "calls 'h', whose code still holds: warp shuffle (t.cu:12)");
  CHECK(kernels[1].status == "translated");
  CHECK(r.cl_text == "/* gc2cl: h is not translated: see the report */\n"
                     "/* gc2cl: k1 is not translated: see the report */\n"
                     "__kernel void k2(__global int *y)\n{\n  y[0] = 2;\n}\n");
}

TEST_CASE("build files: CMake project and, for kalray-make, a Makefile", "[build]") {
  TargetProfile kalray;
  kalray.name = "kalray-mppa-coolidge2";
  kalray.build_system = "kalray-make";
  kalray.build_options = {"-cl-std=CL1.2"};
  const std::vector<TranslatedTu> tus = {{"a.cu", "a.cpp", "a.cl", false},
                                         {"examples/main.cu", "examples/main.cpp", "", true}};
  const std::vector<OutputFile> files = generate_build_files(tus, {"util.c"}, kalray, "my-export");
  REQUIRE(files.size() == 2);
  CHECK(files[0].relative_path == "CMakeLists.txt");
  const std::string& cmake = files[0].bytes;
  CHECK(cmake.find("add_library(my_export STATIC\n  a.cpp\n  util.c)") != std::string::npos);
  CHECK(cmake.find("add_executable(main examples/main.cpp)") != std::string::npos);
  CHECK(cmake.find("add_subdirectory(\"${GC2CL_ROOT}/helper_runtime\" gc2cl_helper_runtime EXCLUDE_FROM_ALL)") !=
        std::string::npos);
  CHECK(cmake.find("configure_file(${cl} ${CMAKE_CURRENT_BINARY_DIR}/${cl_name} COPYONLY)") !=
        std::string::npos);
  // The library emulations are linked where the translated sources call them (read at configure
  // time), the library's PUBLIC so that its executables get them too.
  CHECK(cmake.find("foreach(src a.cpp util.c)\n  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${src} gc2cl_text)") !=
        std::string::npos);
  CHECK(cmake.find("target_link_libraries(my_export PUBLIC gc2cl::blas)") != std::string::npos);
  CHECK(cmake.find("target_link_libraries(main PRIVATE gc2cl::solver)") != std::string::npos);
  CHECK(files[1].relative_path == "Makefile");
  CHECK(files[1].bytes.find("KERNELS := a.pocl") != std::string::npos);
  CHECK(files[1].bytes.find("$(POCLCC) -b \"$(POCLCC_BUILD_OPTIONS)\" -o $@ $<") != std::string::npos);
  TargetProfile pocl;
  pocl.build_system = "cmake";
  CHECK(generate_build_files(tus, {}, pocl, "x").size() == 1);
}

TEST_CASE("split: file-scope macros device code uses travel into the .cl", "[split]") {
  const Split s = split(R"(#include "rtwtypes.h"
#define N_ELEMS 64
#define CUDACHECK(call) checkCudaError(call, __FILE__, __LINE__)
static __global__ __launch_bounds__(64, 1) void k(real_T y[64])
{
  y[0] = static_cast<real_T>(N_ELEMS);
}
void host(real_T (*gpu_y)[64])
{
  k<<<1U, 64U>>>(*gpu_y);
}
)");
  CHECK(s.device.find("#define N_ELEMS 64\n") != std::string::npos);
  CHECK(s.device.find("CUDACHECK") == std::string::npos);
  CHECK(s.host.find("#define N_ELEMS 64\n") != std::string::npos);
}

TEST_CASE("split: __shared__ in a helper and initialised device globals are reported", "[split]") {
  // (An uninitialised __device__ variable is a symbol buffer: golden case device_symbols.)
  const Split s = split(R"(__device__ real_T g_acc = 1.0;
static __device__ real_T h(real_T v)
{
  __shared__ real_T part[32];
  part[0] = v;
  return part[0];
}
static __global__ __launch_bounds__(32, 1) void k1(real_T y[1])
{
  y[0] = h(1.0);
}
static __global__ __launch_bounds__(32, 1) void k2(real_T y[1])
{
  y[0] = g_acc;
}
void host(real_T (*gpu_y)[1])
{
  k1<<<1U, 32U>>>(*gpu_y);
  k2<<<1U, 32U>>>(*gpu_y);
}
)");
  REQUIRE(s.result.kernels.size() == 2);
  CHECK(s.result.kernels[0].status == "unsupported");
  CHECK(s.result.kernels[0].reason.find("calls __device__ helper 'h'") == 0);
  CHECK(s.result.kernels[1].status == "unsupported");
  CHECK(s.result.kernels[1].reason == "uses file-scope __device__ variable 'g_acc'");
  std::vector<std::string> codes;
  for (const Diagnostic& d : s.result.diagnostics) codes.push_back(d.code + "@" + std::to_string(d.line));
  CHECK(codes == std::vector<std::string>{"GC2CL-W204@1", "GC2CL-W207@2", "GC2CL-W201@8",
                                          "GC2CL-W201@12", "GC2CL-W208@18", "GC2CL-W208@19"});
  CHECK(s.device.find("__kernel") == std::string::npos);
  // Their launches are stubs, reported at the call.
  CHECK(s.host.find("/* gc2cl: kernel k1 is not translated (see the report) */") != std::string::npos);
  CHECK(s.result.diagnostics[4].message ==
        "launch of kernel 'k1', which is not translated: " + s.result.kernels[0].reason);
}

TEST_CASE("split: a __device__ symbol declared twice is rewritten once in a helper", "[split]") {
  // Invalid CUDA (a redefinition), but the split must keep every copied piece inside the file:
  // both declarations once gave the same use two overlapping edits.
  const std::string cu = R"(__device__ int32_T counter;
__device__ int32_T counter;
static __device__ int32_T bump(int32_T v)
{
  return counter + v;
}
)";
  const Split s = split(cu);
  for (const Piece& p : s.result.device)
    if (p.kind == Piece::Kind::Copy) CHECK((p.source.begin <= p.source.end && p.source.end <= cu.size()));
  CHECK(s.device.find("return (*counter) + v;") != std::string::npos);
  CHECK(s.device.find("(*counter)", s.device.find("(*counter)") + 1) == std::string::npos);
}

TEST_CASE("build isolation: only the kernels that break the build are cut", "[status]") {
  const std::string cl = "__kernel void good(__global int *y)\n{\n  y[0] = 1;\n}\n"
                         "__kernel void bad(__global float *y)\n{\n  atomic_add(&y[0], 1.0f);\n}\n";
  // A fake compiler: any text holding "atomic_add(&y[0], 1.0f)" fails.
  int builds = 0;
  const ClBuilder fake = [&](const std::string& text, std::string* log) {
    ++builds;
    if (text.find("atomic_add(&y[0], 1.0f)") == std::string::npos) return true;
    *log = "t.cl:7:3: error: no matching function for call to 'atomic_add'\nmore";
    return false;
  };
  std::vector<KernelRecord> kernels(2);
  kernels[0].name = "good";
  kernels[0].status = "translated";
  kernels[1].name = "bad";
  kernels[1].status = "translated";
  const IsolationResult r = isolate_unbuildable_kernels(cl, fake, &kernels);
  CHECK(r.built);
  CHECK(r.failing == std::vector<std::string>{"bad"});
  CHECK(kernels[0].status == "translated");
  CHECK(kernels[1].status == "unsupported");
  CHECK(kernels[1].reason ==
        "the OpenCL build fails: t.cl:7:3: error: no matching function for call to 'atomic_add'");
  CHECK(r.cl_text.find("__kernel void good") != std::string::npos);
  CHECK(r.cl_text.find("__kernel void bad") == std::string::npos);
  CHECK(builds == 2);  // whole file, then the file without the function the error line is in
}

TEST_CASE("build isolation: a helper that does not build takes its callers, not the file", "[status]") {
  const std::string cl = "int helper(int v)\n{\n  return ns::f(v);\n}\n"
                         "__kernel void uses(__global int *y)\n{\n  y[0] = helper(y[0]);\n}\n"
                         "__kernel void plain(__global int *y)\n{\n  y[0] = 2;\n}\n";
  int builds = 0;
  const ClBuilder fake = [&](const std::string& text, std::string* log) {
    ++builds;
    if (text.find("ns::f") == std::string::npos) return true;
    *log = "t.cl:3:10: error: use of undeclared identifier 'ns'";
    return false;
  };
  std::vector<KernelRecord> kernels(2);
  kernels[0].name = "uses";
  kernels[0].status = "translated";
  kernels[1].name = "plain";
  kernels[1].status = "translated";
  const IsolationResult r = isolate_unbuildable_kernels(cl, fake, &kernels);
  CHECK(r.built);
  CHECK(r.failing == std::vector<std::string>{"uses"});
  CHECK(kernels[0].reason ==
        "calls 'helper', whose OpenCL build fails: t.cl:3:10: error: use of undeclared identifier 'ns'");
  CHECK(kernels[1].status == "translated");
  CHECK(r.cl_text.find("__kernel void plain") != std::string::npos);
  CHECK(r.cl_text.find("ns::f") == std::string::npos);
  CHECK(builds == 2);
}
