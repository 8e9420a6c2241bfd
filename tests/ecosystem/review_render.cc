// Test driver for the review library, standing in for `gc2cl review` until the CLI calls it:
//   review_render --fixture DIR                      write the fixture translation under DIR
//   review_render EXPORT OUT HTML [SARIF]            load OUT's report, write the page (and SARIF)
//   review_render --sarif-edge-cases FILE            SARIF with every optional part present/absent
#include <cstdio>
#include <fstream>
#include <string>

#include "review/review_html.h"
#include "review/review_input.h"
#include "review/sarif.h"
#include "review_fixture.h"

namespace {

bool write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--fixture") {
    return gc2cl::testing::write_review_fixture(argv[2]) ? 0 : 1;
  }
  if (argc == 3 && std::string(argv[1]) == "--sarif-edge-cases") {
    using gc2cl::Severity;
    std::vector<gc2cl::Diagnostic> diags = {
        {"GC2CL-W201", Severity::Warning, "src/a kernel.cu", 23, 3, "gpucoder/warp-shuffle",
         "warp shuffle \"x\" <y> is not supported", "use a work-group reduction"},
        {"GC2CL-E020", Severity::Error, "", 0, 0, "", "export folder missing", ""},
        {"GC2CL-W302", Severity::Note, "bad\xFF.cu", 4, 0, "leftover/host", "left \xC0 over", ""},
        {"GC2CL-E040", Severity::Error, "x.cu", 0, 0, "r/one", "", "hint only"},
    };
    std::string sarif = gc2cl::to_sarif(diags, {"gc2cl", "0.1.0", "https://example.invalid/gc2cl"},
                                        {{"gpucoder/warp-shuffle", "warp shuffles", "see docs"},
                                         {"r/one", "", ""}},
                                        {gc2cl::directory_uri("/tmp/my export")});
    return write(argv[2], sarif) ? 0 : 1;
  }
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: review_render EXPORT OUT HTML [SARIF] | --fixture DIR\n");
    return 2;
  }
  gc2cl::ReviewLoadResult loaded = gc2cl::load_review_input(argv[1], argv[2]);
  for (const gc2cl::Diagnostic& d : loaded.errors) {
    std::fprintf(stderr, "%s: error[%s] %s\n", d.file.c_str(), d.code.c_str(), d.message.c_str());
  }
  if (!loaded.ok) return 1;
  if (!write(argv[3], gc2cl::render_review_html(loaded.input))) return 1;
  if (argc == 5) {
    std::vector<gc2cl::SarifRule> rules;
    for (const gc2cl::RuleInfo& r : loaded.input.rules) rules.push_back({r.id, r.description, r.message});
    gc2cl::SarifTool tool{loaded.input.tool_name, loaded.input.tool_version, ""};
    if (!write(argv[4], gc2cl::to_sarif(loaded.input.diagnostics, tool, rules))) return 1;
  }
  return 0;
}
