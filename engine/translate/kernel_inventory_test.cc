// Nothing vanishes: kernel shapes the structure scan cannot parse are still reported, as
// unsupported records with a reason and an error at their line, and their launches say why.
#include <catch2/catch.hpp>

#include "translate/kernel_inventory.h"
#include "translate/split_for_test.h"

using namespace gc2cl;

namespace {

const KernelRecord* record(const SplitResult& r, const std::string& name) {
  for (const KernelRecord& k : r.kernels)
    if (k.cuda_name == name) return &k;
  return nullptr;
}

int count_code(const SplitResult& r, const std::string& code) {
  int n = 0;
  for (const Diagnostic& d : r.diagnostics) n += d.code == code;
  return n;
}

}  // namespace

TEST_CASE("kernel inventory: every __global__ the scan cannot parse is reported") {
  const std::string cu =
      "static __global__ void (paren_kernel)(double *x)\n{\n  x[0] = 1.0;\n}\n"
      "static __global__ auto trailing_kernel(double *x) -> void\n{\n  x[0] = 2.0;\n}\n"
      "static __global__ void only_declared(double *x) throw(;\n"
      "static __global__ void ok_kernel(double *x)\n{\n  x[0] = 3.0;\n}\n"
      "void host(double *x)\n{\n  trailing_kernel<<<1, 32>>>(x);\n  ok_kernel<<<1, 32>>>(x);\n}\n";
  const Split s = split(cu);
  REQUIRE(record(s.result, "ok_kernel") != nullptr);
  CHECK(record(s.result, "ok_kernel")->status == "translated");
  for (const char* name : {"paren_kernel", "trailing_kernel", "only_declared"}) {
    const KernelRecord* k = record(s.result, name);
    INFO(name);
    REQUIRE(k != nullptr);
    CHECK(k->status == "unsupported");
    CHECK(k->reason.find("kernel definition not understood") == 0);
    CHECK(k->file == "t.cu");
  }
  CHECK(record(s.result, "paren_kernel")->line == 1);
  CHECK(record(s.result, "trailing_kernel")->line == 5);
  CHECK(record(s.result, "only_declared")->reason.find("declaration") != std::string::npos);
  CHECK(count_code(s.result, "GC2CL-E205") == 3);
  // The launch of an unparsed kernel names the line of its definition.
  bool launch_explained = false;
  for (const Diagnostic& d : s.result.diagnostics)
    if (d.code == "GC2CL-E201" && d.message.find("whose definition gc2cl did not understand (line 5)") !=
                                       std::string::npos)
      launch_explained = true;
  CHECK(launch_explained);
  CHECK(s.device.find("ok_kernel") != std::string::npos);
}

TEST_CASE("kernel inventory: parsed kernels, their prototypes and template arguments are not reported") {
  const std::string cu =
      "static __global__ void k1(const coder::gpu_array<double, 2> x, int n);\n"
      "static __global__ __launch_bounds__(1024, 1) void k1(const coder::gpu_array<double, 2> x, int n)\n"
      "{\n}\n";
  SourceText src("t.cu", cu);
  const Structure st = scan_structure(src);
  CHECK(unparsed_kernels(src.code_view(), st).empty());
  CHECK(unparsed_launches(src.code_view(), st).empty());
}
