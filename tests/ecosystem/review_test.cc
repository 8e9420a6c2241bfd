// Unit tests of the review library: report loading, HTML escaping and structure, SARIF shape,
// diff hunk annotation and colour. Browser, schema and CMake-package checks are script tests.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "review/diff_annotate.h"
#include "review/review_command.h"
#include "review/review_html.h"
#include "review/review_input.h"
#include "review/sarif.h"
#include "review_fixture.h"

namespace {

std::string temp_dir() {
  char pattern[] = "/tmp/gc2cl-review-XXXXXX";
  const char* dir = mkdtemp(pattern);
  REQUIRE(dir != nullptr);
  return dir;
}

gc2cl::ReviewInput fixture_input() {
  std::string root = temp_dir();
  REQUIRE(gc2cl::testing::write_review_fixture(root));
  gc2cl::ReviewLoadResult r = gc2cl::load_review_input(root + "/export", root + "/out");
  for (const auto& e : r.errors) INFO(e.code << " " << e.file << ": " << e.message);
  REQUIRE(r.ok);
  gc2cl::merge_rule_descriptions(&r.input, gc2cl::testing::fixture_rule_descriptions());
  return r.input;
}

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("load_review_input reads files, outputs, provenance, kernels, rules, diagnostics") {
  gc2cl::ReviewInput in = fixture_input();
  CHECK(in.tool_version == "0.1.0");
  CHECK(in.export_name == "mini");
  CHECK(in.target == "pocl-cpu");
  REQUIRE(in.files.size() == 2);
  CHECK(in.files[0].source_path == "mini.cu");
  REQUIRE(in.files[0].outputs.size() == 2);
  CHECK(in.files[0].outputs[0].relative_path == "mini.cpp");
  CHECK(in.files[0].outputs[0].provenance.size() == 3);
  CHECK(in.files[0].outputs[1].provenance.size() == 5);
  const gc2cl::ProvenanceEntry& launch = in.files[0].outputs[0].provenance[2];
  CHECK(launch.rule == "generator/launch");
  CHECK(in.files[0].original.substr(launch.source.begin, launch.source.size()) ==
        "mini_kernel1<<<1U, 256U>>>(*gpu_x, *gpu_y);");
  REQUIRE(in.kernels.size() == 2);
  CHECK(in.kernels[1].status == "unsupported");
  REQUIRE(in.diagnostics.size() == 2);
  CHECK(in.diagnostics[0].line == 23);
  CHECK(in.diagnostics[0].severity == gc2cl::Severity::Warning);
  // Rules: the report's six, the generators seen only in provenance, and the one leftover check
  // a diagnostic names (not the undiagnosed one), sorted by id; descriptions merged in.
  REQUIRE(in.rules.size() == 11);
  CHECK(in.rules.front().id == "generator/device-prelude");
  CHECK(in.rules.back().id == "leftover/host-cuda");
  CHECK(in.rules.back().hits == 1);
  CHECK(in.rules[8].id == "gpucoder/thread-index");
  CHECK(in.rules[8].description == "threadIdx.x -> get_local_id(0)");
  // A record without a source span is an insertion where the previous source ended (here: 0).
  const gc2cl::ProvenanceEntry& prelude = in.files[0].outputs[1].provenance[0];
  CHECK(prelude.rule == "generator/device-prelude");
  CHECK(prelude.source.begin == 0);
  CHECK(prelude.source.empty());
}

TEST_CASE("load_review_input failures are values naming the problem") {
  struct Case {
    const char* report;
    const char* code;
    const char* message_part;
  };
  const Case cases[] = {
      {"{not json", "GC2CL-E050", "not valid JSON"},
      {"[1, 2]", "GC2CL-E050", "not a JSON object"},
      {R"({"files": 3})", "GC2CL-E050", "'files' is not a list"},
      {R"({"files": [{"source": "../etc/passwd", "outputs": []}]})", "GC2CL-E050", "leaves its folder"},
      {R"({"files": [{"source": "missing.cu", "outputs": []}]})", "GC2CL-E020", "cannot read"},
      {R"({"files": [{"source": "mini.cu", "outputs": ["mini.cpp"]}],
           "provenance": [{"rule": "x", "output": "mini.cpp", "source_span": [0, 99999],
                           "output_span": [0, 1]}]})",
       "GC2CL-E050", "outside its texts"},
  };
  std::string root = temp_dir();
  REQUIRE(gc2cl::testing::write_review_fixture(root));
  for (const Case& c : cases) {
    gc2cl::ReviewLoadResult r = gc2cl::parse_review_report(c.report, root + "/export", root + "/out");
    INFO("report: " << c.report);
    REQUIRE_FALSE(r.ok);
    REQUIRE_FALSE(r.errors.empty());
    CHECK(r.errors[0].code == c.code);
    CHECK(r.errors[0].message.find(c.message_part) != std::string::npos);
  }
  gc2cl::ReviewLoadResult missing = gc2cl::load_review_input(root + "/export", root + "/nowhere");
  CHECK_FALSE(missing.ok);
  CHECK(missing.errors.at(0).code == "GC2CL-E020");
}

TEST_CASE("load_review_input accepts the alternative report shapes") {
  std::string root = temp_dir();
  REQUIRE(gc2cl::testing::write_review_fixture(root));
  // Hit counts as a map, provenance nested in the outputs, spans as objects.
  const char* report = R"({
    "version": "9.9", "rule_hits": {"a/one": 2, "a/zero": 0},
    "files": [{"path": "mini.h", "outputs": [{"path": "mini.h", "provenance": [
      {"rule": "a/one", "source_span": {"begin": 0, "end": 7}, "output_span": {"begin": 0, "end": 7}}]}]}]
  })";
  gc2cl::ReviewLoadResult r = gc2cl::parse_review_report(report, root + "/export", root + "/out");
  REQUIRE(r.ok);
  CHECK(r.input.tool_version == "9.9");
  REQUIRE(r.input.files.size() == 1);
  REQUIRE(r.input.files[0].outputs[0].provenance.size() == 1);
  CHECK(r.input.files[0].outputs[0].provenance[0].source.end == 7);
  REQUIRE(r.input.rules.size() == 2);
  CHECK(r.input.rules[0].hits == 2);
}

TEST_CASE("html_escape escapes markup and replaces invalid UTF-8") {
  struct Case {
    std::string in, out;
  };
  const Case cases[] = {
      {"a<b>&\"c'", "a&lt;b&gt;&amp;&quot;c&#39;"},
      {"\xC3\xA9t\xC3\xA9", "\xC3\xA9t\xC3\xA9"},               // valid UTF-8 kept
      {"x\xFFy", "x&#xFFFD;y"},                                 // stray byte
      {"\xC0\xAF", "&#xFFFD;&#xFFFD;"},                         // overlong
      {"\xE2\x82", "&#xFFFD;&#xFFFD;"},                         // truncated
      {"a\rb", "a<span class=\"ctl\">\\x0D</span>b"},           // control byte shown
      {"tab\there", "tab\there"},
  };
  for (const Case& c : cases) {
    INFO("input: " << c.in);
    CHECK(gc2cl::html_escape(c.in) == c.out);
  }
}

TEST_CASE("render_review_html: self-contained, escaped, every change linked to its rule") {
  gc2cl::ReviewInput in = fixture_input();
  std::string html = gc2cl::render_review_html(in);
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  // Nothing external: no src/href to another document, no URL scheme.
  CHECK(html.find("src=") == std::string::npos);
  CHECK(html.find("http://") == std::string::npos);
  CHECK(html.find("https://") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(count(html, "href=\"") == count(html, "href=\"#"));
  // Source text escaped: the comment's <one kernel> never reaches the page as a tag.
  CHECK(html.find("<one kernel>") == std::string::npos);
  CHECK(html.find("&lt;one kernel&gt; &amp; &quot;quotes&quot;") != std::string::npos);
  CHECK(html.find("mini_kernel1&lt;&lt;&lt;1U, 256U&gt;&gt;&gt;") != std::string::npos);
  // Summary figures.
  CHECK(html.find("<div class=\"card\" id=\"sum-kernels-translated\"><b>1</b>") != std::string::npos);
  CHECK(html.find("<div class=\"card\" id=\"sum-kernels-unsupported\"><b>1</b>") != std::string::npos);
  CHECK(html.find("<b>10</b><span>rules fired of 11</span>") != std::string::npos);
  // Every provenance entry is a row in a change table, linked to its rule's row.
  CHECK(count(html, "<tr class=\"change\"") == 8);
  for (const gc2cl::RuleInfo& r : in.rules) {
    if (r.hits == 0 || r.id.rfind("gpucoder/warp", 0) == 0 || r.id.rfind("leftover/", 0) == 0) continue;
    INFO("rule " << r.id);
    CHECK(html.find(">" + r.id + "</a>") != std::string::npos);
  }
  // Both sides of the launch edit exist and point at its change row.
  CHECK(html.find("id=\"f0o0c2s\"") != std::string::npos);
  CHECK(html.find("id=\"f0o0c2o\"") != std::string::npos);
  CHECK(html.find("<tr class=\"change\" id=\"f0o0c2\">") != std::string::npos);
  // The kernel body deleted from the .cpp shows as a deletion marker on the output side.
  CHECK(html.find("id=\"f0o0c1o\"") != std::string::npos);
  // Diagnostics jump to their lines, which exist and are flagged.
  CHECK(html.find("href=\"#f0o0s-L23\">mini.cu:23</a>:3") != std::string::npos);
  CHECK(html.find("<div class=\"l dg\" id=\"f0o0s-L23\">") != std::string::npos);
  CHECK(html.find("href=\"#f0o0o-L16\">mini.cpp:16</a>") != std::string::npos);
  CHECK(html.find("id=\"f0o0o-L16\"") != std::string::npos);
  // A header copied unchanged has no panes.
  CHECK(html.find("Copied unchanged.") != std::string::npos);
}

TEST_CASE("render_review_html is deterministic and anchors are unique") {
  gc2cl::ReviewInput in = fixture_input();
  std::string a = gc2cl::render_review_html(in);
  CHECK(a == gc2cl::render_review_html(in));
  std::map<std::string, int> ids;
  for (std::size_t at = a.find(" id=\""); at != std::string::npos; at = a.find(" id=\"", at + 1)) {
    std::size_t end = a.find('"', at + 5);
    ++ids[a.substr(at + 5, end - at - 5)];
  }
  for (const auto& [id, n] : ids) {
    INFO("id " << id);
    CHECK(n == 1);
  }
  // Every in-page link has a target.
  for (std::size_t at = a.find("href=\"#"); at != std::string::npos; at = a.find("href=\"#", at + 1)) {
    std::size_t end = a.find('"', at + 7);
    std::string target = a.substr(at + 7, end - at - 7);
    INFO("link #" << target);
    CHECK(ids.count(target) == 1);
  }
}

TEST_CASE("render_review_html falls back to a line diff when an output has no provenance") {
  gc2cl::ReviewInput in;
  gc2cl::ReviewFile f;
  f.source_path = "a.cu";
  f.original = "one\ntwo\nthree\n";
  gc2cl::EmittedText t;
  t.relative_path = "a.cpp";
  t.text = "one\nTWO\nthree\nfour\n";
  f.outputs.push_back(t);
  in.files.push_back(f);
  std::string html = gc2cl::render_review_html(in);
  CHECK(count(html, "<tr class=\"change\"") == 2);
  CHECK(count(html, "(no provenance)") == 2);
}

TEST_CASE("to_sarif writes one result per diagnostic with locations and rule descriptors") {
  std::vector<gc2cl::Diagnostic> diags(3);
  diags[0] = {"GC2CL-W201", gc2cl::Severity::Warning, "src/mini kernel.cu", 23, 3, "gpucoder/warp-shuffle",
              "warp shuffle \"x\" is not supported", "use a work-group reduction"};
  diags[1] = {"GC2CL-E020", gc2cl::Severity::Error, "", 0, 0, "", "export missing", ""};
  diags[2] = {"GC2CL-W302", gc2cl::Severity::Note, "bad\xFF.cu", 4, 0, "leftover/host", "left", ""};
  std::string text = gc2cl::to_sarif(diags, {"gc2cl", "0.1.0", ""},
                                     {{"gpucoder/warp-shuffle", "warp shuffles", "see docs"}},
                                     {gc2cl::directory_uri("/tmp/my export")});
  nlohmann::json log = nlohmann::json::parse(text);
  CHECK(log["version"] == "2.1.0");
  const auto& run = log["runs"][0];
  CHECK(run["tool"]["driver"]["name"] == "gc2cl");
  CHECK(run["originalUriBaseIds"]["SRCROOT"]["uri"] == "file:///tmp/my%20export/");
  REQUIRE(run["results"].size() == 3);
  const auto& r0 = run["results"][0];
  CHECK(r0["ruleId"] == "gpucoder/warp-shuffle");
  CHECK(r0["level"] == "warning");
  CHECK(r0["message"]["text"] == "warp shuffle \"x\" is not supported\nhint: use a work-group reduction");
  CHECK(r0["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] == "src/mini%20kernel.cu");
  CHECK(r0["locations"][0]["physicalLocation"]["region"]["startLine"] == 23);
  CHECK(r0["locations"][0]["physicalLocation"]["region"]["startColumn"] == 3);
  CHECK(r0["properties"]["code"] == "GC2CL-W201");
  const auto& r1 = run["results"][1];
  CHECK(r1["ruleId"] == "GC2CL-E020");
  CHECK_FALSE(r1.contains("locations"));
  CHECK(run["results"][2]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] == "bad%FF.cu");
  // Rules sorted by id; ruleIndex points at the right one.
  const auto& rules = run["tool"]["driver"]["rules"];
  REQUIRE(rules.size() == 3);
  for (const auto& r : run["results"]) CHECK(rules[r["ruleIndex"].get<int>()]["id"] == r["ruleId"]);
  CHECK(rules[r0["ruleIndex"].get<int>()]["shortDescription"]["text"] == "warp shuffles");
  CHECK(text == gc2cl::to_sarif(diags, {"gc2cl", "0.1.0", ""},
                                {{"gpucoder/warp-shuffle", "warp shuffles", "see docs"}},
                                {gc2cl::directory_uri("/tmp/my export")}));
}

TEST_CASE("annotate_diff_hunks names the rules behind each hunk and keeps the diff valid") {
  gc2cl::ReviewInput in = fixture_input();
  // A diff as `gc2cl diff` writes it for mini.cu -> mini.cpp: the include hunk and the launch hunk.
  const std::string diff =
      "--- a/mini.cu\n"
      "+++ b/mini.cpp\n"
      "@@ -1,4 +1,4 @@\n"
      " // mini.cu: GPU Coder style export <one kernel> & \"quotes\"\n"
      " #include \"mini.h\"\n"
      "-#include \"cuda_runtime.h\"\n"
      "-\n"
      "+#include \"opencl_helper.h\"\n"
      "+static const gc2cl::ProgramRef gc2cl_program{\"mini.cl\", nullptr};\n"
      "@@ -21,2 +13,3 @@ void mini(const real_T x[256], real_T y[256])\n"
      "-  mini_kernel1<<<1U, 256U>>>(*gpu_x, *gpu_y);\n"
      "+  gc2cl::launch(gc2cl_program, \"mini_kernel1\", 1U, 256U,\n"
      "+                {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_y)});\n"
      "   cudaMemcpy(&y[0], gpu_y, 2048UL, cudaMemcpyDeviceToHost);\n"
      "--- /dev/null\n"
      "+++ b/mini.cl\n"
      "@@ -0,0 +1,2 @@\n"
      "+#include \"gc2cl_device.h\"\n"
      "+__kernel void mini_kernel1(__global const real_T *x, __global real_T *y)\n"
      "--- a/other.cu\n"
      "+++ b/other.cpp\n"
      "@@ -1 +1 @@\n"
      "-x\n"
      "+y\n";
  std::string annotated = gc2cl::annotate_diff_hunks(diff, in);
  const std::string expected =
      "--- a/mini.cu\n"
      "+++ b/mini.cpp\n"
      "@@ -1,4 +1,4 @@ [rules: gpucoder/include-cuda-runtime]\n"
      " // mini.cu: GPU Coder style export <one kernel> & \"quotes\"\n"
      " #include \"mini.h\"\n"
      "-#include \"cuda_runtime.h\"\n"
      "-\n"
      "+#include \"opencl_helper.h\"\n"
      "+static const gc2cl::ProgramRef gc2cl_program{\"mini.cl\", nullptr};\n"
      "@@ -21,2 +13,3 @@ [rules: generator/launch] void mini(const real_T x[256], real_T y[256])\n"
      "-  mini_kernel1<<<1U, 256U>>>(*gpu_x, *gpu_y);\n"
      "+  gc2cl::launch(gc2cl_program, \"mini_kernel1\", 1U, 256U,\n"
      "+                {gc2cl::global_arg(*gpu_x), gc2cl::global_arg(*gpu_y)});\n"
      "   cudaMemcpy(&y[0], gpu_y, 2048UL, cudaMemcpyDeviceToHost);\n"
      "--- /dev/null\n"
      "+++ b/mini.cl\n"
      "@@ -0,0 +1,2 @@ [rules: generator/device-prelude, generator/kernel-signature]\n"
      "+#include \"gc2cl_device.h\"\n"
      "+__kernel void mini_kernel1(__global const real_T *x, __global real_T *y)\n"
      "--- a/other.cu\n"
      "+++ b/other.cpp\n"
      "@@ -1 +1 @@ [rules: (unattributed)]\n"
      "-x\n"
      "+y\n";
  CHECK(annotated == expected);
  // Lines inside a hunk body that look like headers are body lines, not headers.
  const std::string tricky = "--- a/x\n+++ b/x\n@@ -1,2 +1,1 @@\n--- a/y\n-@@ -9 +9 @@\n+z\n";
  std::string t = gc2cl::annotate_diff_hunks(tricky, in);
  CHECK(t == "--- a/x\n+++ b/x\n@@ -1,2 +1,1 @@ [rules: (unattributed)]\n--- a/y\n-@@ -9 +9 @@\n+z\n");
}

TEST_CASE("colorize_diff colours only in Ansi mode and color_mode_for a file is Plain") {
  const std::string diff = "--- a/x\n+++ b/x\n@@ -1 +1 @@ [rules: r/a] f\n-old\n+new\n ctx\n";
  CHECK(gc2cl::colorize_diff(diff, gc2cl::ColorMode::Plain) == diff);
  CHECK(gc2cl::colorize_diff(diff, gc2cl::ColorMode::Ansi) ==
        "\x1b[1m--- a/x\x1b[0m\n\x1b[1m+++ b/x\x1b[0m\n\x1b[36m@@ -1 +1 @@\x1b[0m\x1b[33m [rules: r/a]\x1b[0m f\n"
        "\x1b[31m-old\x1b[0m\n\x1b[32m+new\x1b[0m\n ctx\n");
  std::FILE* f = std::tmpfile();
  REQUIRE(f != nullptr);
  CHECK(gc2cl::color_mode_for(fileno(f)) == gc2cl::ColorMode::Plain);
  std::fclose(f);
}

TEST_CASE("review_command writes the page and SARIF files, and reports what it cannot do") {
  std::string root = temp_dir();
  REQUIRE(gc2cl::testing::write_review_fixture(root));
  gc2cl::ReviewWriteResult page =
      gc2cl::write_review_html(root + "/export", root + "/out", nullptr, root + "/review.html");
  REQUIRE(page.ok);
  std::ifstream html(root + "/review.html");
  std::stringstream ss;
  ss << html.rdbuf();
  CHECK(ss.str().find("data-path=\"mini.cu\"") != std::string::npos);

  gc2cl::ReviewWriteResult bad =
      gc2cl::write_review_html(root + "/export", root + "/out", nullptr, root + "/no/such/dir/r.html");
  REQUIRE_FALSE(bad.ok);
  CHECK(bad.errors.at(0).code == "GC2CL-E022");
  gc2cl::ReviewWriteResult missing =
      gc2cl::write_review_html(root + "/export", root + "/nowhere", nullptr, root + "/r.html");
  REQUIRE_FALSE(missing.ok);
  CHECK(missing.errors.at(0).code == "GC2CL-E020");

  std::vector<gc2cl::Diagnostic> diags(1);
  diags[0] = {"GC2CL-W301", gc2cl::Severity::Warning, "mini.cu", 8, 5, "leftover/threadIdx", "left", ""};
  REQUIRE(gc2cl::write_sarif_file(diags, nullptr, "0.1.0", root + "/export", root + "/out.sarif").ok);
  std::ifstream sarif(root + "/out.sarif");
  nlohmann::json log = nlohmann::json::parse(sarif);
  std::string base = log["runs"][0]["originalUriBaseIds"]["SRCROOT"]["uri"];
  CHECK(base.rfind("file:///", 0) == 0);
  CHECK(base.size() > 8);
  CHECK(base.back() == '/');

  std::vector<gc2cl::Diagnostic> errors;
  const std::string diff = "--- a/mini.cu\n+++ b/mini.cl\n@@ -8 +5 @@\n-x\n+y\n";
  CHECK(gc2cl::present_diff(diff, root + "/export", root + "/out", gc2cl::Annotate::No,
                            gc2cl::ColorMode::Plain, &errors) == diff);
  std::string annotated = gc2cl::present_diff(diff, root + "/export", root + "/out",
                                              gc2cl::Annotate::Yes, gc2cl::ColorMode::Plain, &errors);
  CHECK(errors.empty());
  CHECK(annotated.find("@@ -8 +5 @@ [rules: gpucoder/block-index, gpucoder/static-cast, "
                       "gpucoder/thread-index]") != std::string::npos);
  gc2cl::present_diff(diff, root + "/export", root + "/nowhere", gc2cl::Annotate::Yes,
                      gc2cl::ColorMode::Plain, &errors);
  CHECK(errors.size() == 1);
}

TEST_CASE("render_review_html: nested edits show the innermost, CRLF and bad bytes survive") {
  gc2cl::ReviewInput in;
  gc2cl::ReviewFile f;
  f.source_path = "k.cu";
  f.original = "a\r\nKERNEL(threadIdx.x)\xFF\r\nz\r\n";
  gc2cl::EmittedText t;
  t.relative_path = "k.cl";
  t.text = "a\r\n__kernel(get_local_id(0))\xFF\r\nz\r\n";
  // The generator wrote "__kernel(get_local_id(0))" for KERNEL(...); a later rule rewrote the inner
  // part, so the provenance has the outer generated run split around the inner rule's run.
  std::size_t s0 = f.original.find("KERNEL"), s1 = f.original.find(")") + 1;
  std::size_t o0 = t.text.find("__kernel"), oi = t.text.find("get_local"), oe = t.text.find("(0)") + 3;
  std::size_t o1 = t.text.find("))") + 2;
  std::size_t si = f.original.find("threadIdx"), se = si + 11;
  t.provenance = {{"gen/kernel", {s0, s1}, {o0, oi}},
                  {"rule/tid", {si, se}, {oi, oe}},
                  {"gen/kernel", {s0, s1}, {oe, o1}}};
  f.outputs.push_back(t);
  in.files.push_back(f);
  in.rules = {{"gen/kernel", 2, "", "", ""}, {"rule/tid", 1, "threadIdx.x", "supported", ""}};
  std::string html = gc2cl::render_review_html(in);
  // Original side: "threadIdx.x" belongs to the inner rule (change 1), KERNEL( to the generator.
  CHECK(html.find("data-c=\"f0o0c1\" id=\"f0o0c1s\" title=\"rule rule/tid: threadIdx.x\">threadIdx.x</a>") !=
        std::string::npos);
  CHECK(html.find("title=\"rule gen/kernel\">KERNEL(</a>") != std::string::npos);
  // Output side: the inner text is the rule's, the text around it the generator's.
  CHECK(html.find("id=\"f0o0c1o\" title=\"rule rule/tid: threadIdx.x\">get_local_id(0)</a>") !=
        std::string::npos);
  // CR shown as \x0D, the stray byte as U+FFFD, lines numbered 1..3 on both sides.
  CHECK(count(html, "<span class=\"ctl\">\\x0D</span>") == 6);
  CHECK(count(html, "&#xFFFD;") == 2);
  CHECK(html.find("id=\"f0o0s-L3\"") != std::string::npos);
  CHECK(html.find("id=\"f0o0s-L4\"") == std::string::npos);
}

TEST_CASE("parse_review_report reads outputs from memory when given the translation's files") {
  std::string root = temp_dir();
  REQUIRE(gc2cl::testing::write_review_fixture(root));
  auto read = [&](const std::string& rel) {
    std::ifstream in(root + "/out/" + rel, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  std::vector<gc2cl::OutputFile> outputs = {{"mini.cpp", read("mini.cpp")},
                                            {"mini.cl", read("mini.cl")},
                                            {"mini.h", read("mini.h")}};
  std::string report = read("gc2cl-report.json");
  gc2cl::ReviewLoadResult from_disk = gc2cl::load_review_input(root + "/export", root + "/out");
  gc2cl::ReviewLoadResult from_memory = gc2cl::parse_review_report(report, root + "/export", outputs);
  REQUIRE(from_memory.ok);
  CHECK(gc2cl::render_review_html(from_memory.input) == gc2cl::render_review_html(from_disk.input));
  REQUIRE(gc2cl::write_review_html(root + "/export", report, outputs, nullptr, root + "/mem.html").ok);
  outputs.pop_back();
  gc2cl::ReviewLoadResult missing = gc2cl::parse_review_report(report, root + "/export", outputs);
  REQUIRE_FALSE(missing.ok);
  CHECK(missing.errors.at(0).file == "mini.h");
}

TEST_CASE("render_review_html: a verify report becomes the Verify section") {
  gc2cl::ReviewInput in = fixture_input();
  CHECK(gc2cl::render_review_html(in).find("id=\"verify\"") == std::string::npos);
  in.verify_report_json = R"({"seed": 1, "target": "pocl-cpu", "summary": {"all_pass": false},
    "entry_points": [{"name": "k<1>", "status": "fail", "runs": [
      {"run": 0, "kind": "uniform", "status": "fail", "outputs": [
        {"name": "out", "status": "fail", "first_index": 7, "reference_value": "1.5",
         "translated_value": "2", "mismatches": 3,
         "kernels": [{"name": "stencil_kernel1", "file": "a.cu", "line": 12}]}]},
      {"run": 1, "kind": "zeros", "status": "pass", "outputs": []}]}]})";
  const std::string html = gc2cl::render_review_html(in);
  CHECK(html.find("<section id=\"verify\">") != std::string::npos);
  CHECK(html.find("not every entry point passes") != std::string::npos);
  CHECK(html.find("<code>k&lt;1&gt;</code>") != std::string::npos);  // escaped
  CHECK(html.find("1 / 2") != std::string::npos);
  CHECK(html.find("<code>out[7]</code> reference 1.5, translated 2 (3 differ); written by "
                  "<code>stencil_kernel1</code> (a.cu:12)") != std::string::npos);
  in.verify_report_json = "{not json";
  CHECK(gc2cl::render_review_html(in).find("verify-report.json is malformed") != std::string::npos);
}
