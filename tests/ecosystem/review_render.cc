// Test driver for the review library, standing in for `gc2cl review` until the CLI calls it:
//   review_render --fixture DIR                 write the fixture translation under DIR
//   review_render --sarif-edge-cases FILE       SARIF with every optional part present/absent
//   review_render EXPORT OUT HTML [--sarif F] [--ruleset DIR] [--extra-rules DIR]... [--fixture-rules]
//       load OUT's report, describe its rules (from the ruleset, or the fixture's table), write
//       the page and optionally SARIF (with --ruleset: through review_command.h, as the CLI does).
//   review_render --annotate-diff EXPORT OUT DIFF_IN DIFF_OUT   annotate a diff's hunks
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "review/review_command.h"
#include "review/review_html.h"
#include "review/review_input.h"
#include "review/ruleset_info.h"
#include "review/sarif.h"
#include "review_fixture.h"
#include "rules/ruleset.h"

namespace {

bool write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  return static_cast<bool>(out);
}

int sarif_edge_cases(const std::string& path) {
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
  return write(path, sarif) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--fixture") {
    return gc2cl::testing::write_review_fixture(args[1]) ? 0 : 1;
  }
  if (args.size() == 2 && args[0] == "--sarif-edge-cases") return sarif_edge_cases(args[1]);
  if (args.size() == 5 && args[0] == "--annotate-diff") {
    std::ifstream in(args[3], std::ios::binary);
    std::string diff((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<gc2cl::Diagnostic> errors;
    std::string text = gc2cl::present_diff(diff, args[1], args[2], gc2cl::Annotate::Yes,
                                           gc2cl::ColorMode::Plain, &errors);
    for (const auto& e : errors) std::fprintf(stderr, "%s\n", gc2cl::format_diagnostic(e).c_str());
    return errors.empty() && write(args[4], text) ? 0 : 1;
  }
  if (args.size() < 3) {
    std::fprintf(stderr, "usage: review_render EXPORT OUT HTML [--sarif F] [--ruleset DIR] "
                         "[--extra-rules DIR]... [--fixture-rules]\n");
    return 2;
  }
  std::string sarif_path, ruleset_dir;
  std::vector<std::string> extra;
  bool fixture_rules = false;
  for (std::size_t i = 3; i < args.size(); ++i) {
    if (args[i] == "--sarif" && i + 1 < args.size()) {
      sarif_path = args[++i];
    } else if (args[i] == "--ruleset" && i + 1 < args.size()) {
      ruleset_dir = args[++i];
    } else if (args[i] == "--extra-rules" && i + 1 < args.size()) {
      extra.push_back(args[++i]);
    } else if (args[i] == "--fixture-rules") {
      fixture_rules = true;
    } else {
      std::fprintf(stderr, "review_render: unknown argument '%s'\n", args[i].c_str());
      return 2;
    }
  }
  gc2cl::ReviewLoadResult loaded = gc2cl::load_review_input(args[0], args[1]);
  for (const gc2cl::Diagnostic& d : loaded.errors) {
    std::fprintf(stderr, "%s: error[%s] %s\n", d.file.c_str(), d.code.c_str(), d.message.c_str());
  }
  if (!loaded.ok) return 1;
  if (fixture_rules) {
    gc2cl::merge_rule_descriptions(&loaded.input, gc2cl::testing::fixture_rule_descriptions());
  }
  if (!ruleset_dir.empty()) {
    gc2cl::RulesetLoadResult ruleset = gc2cl::load_ruleset(ruleset_dir, extra);
    if (!ruleset.ok()) {
      for (const gc2cl::Diagnostic& d : ruleset.errors) {
        std::fprintf(stderr, "%s\n", gc2cl::format_diagnostic(d).c_str());
      }
      return 1;
    }
    gc2cl::ReviewWriteResult page =
        gc2cl::write_review_html(args[0], args[1], ruleset.ruleset.get(), args[2]);
    gc2cl::ReviewWriteResult sarif{true, {}};
    if (!sarif_path.empty()) {
      sarif = gc2cl::write_sarif_file(loaded.input.diagnostics, ruleset.ruleset.get(),
                                      loaded.input.tool_version, args[0], sarif_path);
    }
    for (const auto& e : page.errors) std::fprintf(stderr, "%s\n", gc2cl::format_diagnostic(e).c_str());
    for (const auto& e : sarif.errors) std::fprintf(stderr, "%s\n", gc2cl::format_diagnostic(e).c_str());
    return page.ok && sarif.ok ? 0 : 1;
  }
  if (!write(args[2], gc2cl::render_review_html(loaded.input))) return 1;
  if (!sarif_path.empty()) {
    std::vector<gc2cl::SarifRule> rules;
    for (const gc2cl::RuleInfo& r : loaded.input.rules) rules.push_back({r.id, r.description, r.message});
    gc2cl::SarifTool tool{loaded.input.tool_name, loaded.input.tool_version, ""};
    if (!write(sarif_path, gc2cl::to_sarif(loaded.input.diagnostics, tool, rules))) return 1;
  }
  return 0;
}
