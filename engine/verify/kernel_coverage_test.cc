// Kernel coverage: launch logs read back through the report's OpenCL -> CUDA names, differences
// named, and the summary's coverage figures.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "verify/kernel_coverage.h"
#include "verify/verify_report.h"

using namespace gc2cl;
namespace fs = std::filesystem;

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("gc2cl-coverage-test-" + name);
  std::ofstream(p) << text;
  return p.string();
}

KernelCatalog two_kernels() {
  const std::string report = write_temp("report.json", R"({"kernels": [
    {"cuda_name": "scale_kernel1", "name": "scale_kernel1", "status": "translated"},
    {"cuda_name": "sum", "name": "sum_1", "status": "translated"}]})");
  return read_kernel_catalog(report);
}
}  // namespace

TEST_CASE("coverage: the catalog maps OpenCL names back to CUDA names", "[verify]") {
  const KernelCatalog c = two_kernels();
  CHECK(c.cuda_names == std::set<std::string>{"scale_kernel1", "sum"});
  CHECK(c.cuda_name_of.at("sum_1") == "sum");
  CHECK(c.status_of.at("sum") == "translated");
  CHECK(read_kernel_catalog("/nonexistent/report.json").cuda_names.empty());
}

TEST_CASE("coverage: a launch log gives the export's kernels once each and the last launch", "[verify]") {
  const KernelCatalog c = two_kernels();
  const LaunchLog log = read_launch_log(write_temp("cl.launches", "sum_1\ngc2cl_fill\nscale_kernel1\nsum_1\n"), c);
  CHECK(log.kernels == std::vector<std::string>{"scale_kernel1", "sum"});  // gc2cl_fill is not the export's
  CHECK(log.last == "sum");
  const LaunchLog none = read_launch_log("/nonexistent/launches", c);
  CHECK(none.kernels.empty());
  CHECK(none.last.empty());
}

TEST_CASE("coverage: kernels launched on one side only are named", "[verify]") {
  LaunchLog ref, cl;
  ref.kernels = {"a", "b"};
  cl.kernels = {"a", "b"};
  CHECK(launch_difference(ref, cl).empty());
  cl.kernels = {"a", "c"};
  CHECK(launch_difference(ref, cl) ==
        "kernel coverage differs: the reference launched b, the translation did not; "
        "the translation launched c, the reference did not");
}

TEST_CASE("coverage: the summary counts kernels exercised and values compared", "[verify]") {
  VerifyRecord r;
  r.kernels = {"a", "b", "c"};
  EntryRecord e;
  e.name = "f";
  e.status = "pass";
  RunRecord run;
  run.kind = "uniform";
  run.pass = true;
  run.reference_launches.kernels = {"a", "b"};
  run.translated_launches.kernels = {"a", "b"};
  OutputResult o;
  o.comparison.name = "y";
  o.comparison.reference_count = 10;
  o.comparison.undefined = 3;
  o.comparison.pass = true;
  run.outputs.push_back(o);
  run.reference_seconds = 0.002;
  run.translated_seconds = 0.001;
  e.runs.push_back(run);
  r.entries.push_back(e);
  CHECK(r.kernels_exercised() == std::set<std::string>{"a", "b"});
  const std::string summary = verify_summary(r, "report.json");
  INFO(summary);
  CHECK(summary.find("run 0 (uniform, seed 1): pass (1 outputs, 7 values; 3 never written on the device, not compared); "
                     "2 kernels launched; call 2 ms "
                     "reference, 1 ms translated") != std::string::npos);
  CHECK(summary.find("verify: 1/1 entry points pass, 1/1 runs; kernels exercised 2/3 (66%); 7 values compared; "
                     "entry-point call (median of 1) 2 ms reference (CPU), 1 ms translated (OpenCL); report: report.json") !=
        std::string::npos);
  const std::string json = verify_report_json(r);
  CHECK(json.find("\"kernels_not_exercised\": [\n      \"c\"\n    ]") != std::string::npos);
  CHECK(json.find("\"values_compared\": 7") != std::string::npos);
}
