// Pipeline: inventory classification, out-dir refusals, the report's JSON shape, determinism.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "pipeline/inventory.h"
#include "pipeline/out_dir.h"
#include "pipeline/translate.h"
#include "rules/ruleset.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

TEST_CASE("files are classified by name") {
  struct Case {
    const char* path;
    FileKind kind;
  };
  const Case cases[] = {
      {"planner.cu", FileKind::CudaTu},
      {"sub/planner.cu", FileKind::CudaTu},
      {"examples/main.cu", FileKind::ExampleMain},
      {"main.cu", FileKind::CudaTu},
      {"planner_mw_ptx.cu", FileKind::PtxBlob},
      {"k.ptx", FileKind::PtxBlob},
      {"planner.h", FileKind::Header},
      {"MWCudaDimUtility.hpp", FileKind::MathWorksRuntime},
      {"MWLaunchParametersUtilities.cu", FileKind::MathWorksRuntime},
      {"MWConvLayerImpl.cu", FileKind::MathWorksRuntime},
      {"MW_target_hardware_resources.h", FileKind::Header},  // generated per model
      {"util.cuh", FileKind::Header},
      {"planner.c", FileKind::Copied},
      {"buildInfo.mat", FileKind::Copied},
  };
  for (const Case& c : cases) {
    INFO(c.path);
    CHECK(classify_path(c.path) == c.kind);
  }
}

struct TempDir {
  fs::path path;
  TempDir() {
    char buf[] = "/tmp/gc2cl-pipeline-test-XXXXXX";
    path = mkdtemp(buf);
  }
  ~TempDir() { fs::remove_all(path); }
};

void write(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}

std::vector<std::string> messages(const std::vector<Diagnostic>& ds) {
  std::vector<std::string> out;
  for (const Diagnostic& d : ds) out.push_back(d.code + " " + d.message);
  return out;
}

TEST_CASE("out-dir refusals") {
  TempDir t;
  const std::string exp = (t.path / "export").string();
  write(t.path / "export" / "k.cu", "int x;\n");
  write(t.path / "afile", "x");
  write(t.path / "theirs" / "notes.txt", "precious");
  write(t.path / "ours" / "gc2cl-report.json", "{}");
  fs::create_directories(t.path / "empty");
  using V = std::vector<std::string>;
  CHECK(messages(check_out_dir(exp, exp, false)) == V{"GC2CL-E021 the out-dir is the export folder"});
  CHECK(messages(check_out_dir(exp, exp + "/./", false)) ==
        V{"GC2CL-E021 the out-dir is the export folder"});
  CHECK(messages(check_out_dir(exp, exp + "/sub/out", false)) ==
        V{"GC2CL-E021 the out-dir is inside the export folder"});
  CHECK(messages(check_out_dir(exp, t.path.string(), true)) ==
        V{"GC2CL-E021 the export folder is inside the out-dir"});
  CHECK(messages(check_out_dir(exp, (t.path / "afile").string(), true)) ==
        V{"GC2CL-E021 the out-dir exists and is not a folder"});
  CHECK(messages(check_out_dir(exp, (t.path / "theirs").string(), false)) ==
        V{"GC2CL-E021 the out-dir exists and was not made by gc2cl"});
  CHECK(check_out_dir(exp, (t.path / "theirs").string(), true).empty());
  CHECK(check_out_dir(exp, (t.path / "ours").string(), false).empty());
  CHECK(check_out_dir(exp, (t.path / "empty").string(), false).empty());
  CHECK(check_out_dir(exp, (t.path / "new").string(), false).empty());
}

TEST_CASE("write_out_dir replaces an OUT atomically") {
  TempDir t;
  const std::string out = (t.path / "out").string();
  REQUIRE(write_out_dir(out, {{"a.txt", "1"}, {"sub/b.txt", "2"}}) == "");
  REQUIRE(write_out_dir(out, {{"c.txt", "3"}}) == "");
  CHECK(fs::exists(t.path / "out" / "c.txt"));
  CHECK_FALSE(fs::exists(t.path / "out" / "a.txt"));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(t.path)) { (void)e; ++entries; }
  CHECK(entries == 1);  // no temporary or old folder left beside OUT
}

TEST_CASE("the report has the documented shape and no absolute path") {
  RulesetLoadResult rs = load_ruleset(GC2CL_SOURCE_ROOT "/engine/rules/testdata/mini", {});
  REQUIRE(rs.ok());
  TargetProfile target;
  target.name = "test-target";
  const std::string exp = GC2CL_SOURCE_ROOT "/tests/cli/data/small_export";
  Translation a = translate_export(exp, *rs.ruleset, target, true);
  Translation b = translate_export(exp, *rs.ruleset, target, true);
  REQUIRE_FALSE(a.failed);
  CHECK(a.report_json == b.report_json);
  CHECK(a.diff == b.diff);
  CHECK(a.report_json.find(GC2CL_SOURCE_ROOT) == std::string::npos);
  const nlohmann::json r = nlohmann::json::parse(a.report_json);
  std::vector<std::string> keys;
  for (auto it = r.begin(); it != r.end(); ++it) keys.push_back(it.key());
  CHECK(keys == std::vector<std::string>{"diagnostics", "export_name", "files", "gc2cl_version",
                                         "kernels", "provenance", "report_version", "rules",
                                         "rules_never_fired", "ruleset", "summary", "target"});
  CHECK(r["ruleset"] == "mini");
  CHECK(r["target"] == "test-target");
  CHECK(r["export_name"] == "small_export");
  CHECK(r["files"][0] == nlohmann::json{{"kind", "copied"}, {"outputs", {"README.txt"}},
                                        {"source", "README.txt"}});
  REQUIRE(r["kernels"].size() == 1);
  CHECK(r["kernels"][0]["cuda_name"] == "small_kernel1");
  CHECK(r["kernels"][0]["line"] == 11);
  CHECK(r["rules"]["builtins/thread-idx"] == 1);   // the one in the comment is not counted
  CHECK(r["rules"]["host/cuda-memcpy"] == 2);
  bool never = false;
  for (const auto& id : r["rules_never_fired"]) never = never || id == "report/cublas";
  CHECK(never);
  // `static_cast<int32_T>(threadIdx.x)` on line 15 of small.cu went through two phases
  // (builtins, then cxx-lowering): the final record names the last rule and the original span.
  std::ifstream in(exp + "/small.cu", std::ios::binary);
  const std::string cu((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bool traced = false;
  for (const auto& p : r["provenance"]["small.cl"]) {
    if (p["rule"] != "cxx/static-cast") continue;
    const std::size_t begin = p["source"]["begin"], end = p["source"]["end"];
    traced = traced || (p["source_file"] == "small.cu" && p["source"]["line"] == 15 &&
                        cu.substr(begin, end - begin) == "static_cast<int32_T>(threadIdx.x)");
  }
  CHECK(traced);
  CHECK(r["summary"]["translation_units"] == 2);
}

}  // namespace
}  // namespace gc2cl
