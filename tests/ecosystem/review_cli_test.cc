// The review subcommands in-process on a real translation (tests/ecosystem/data/review_export:
// one translated kernel, one unsupported): the page, the diff with and without annotation and
// colour, SARIF of the run, and failures as exit codes with diagnostics.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "review/review_cli.h"

namespace {

const std::string k_export = ECO_DATA_DIR "/review_export";

std::string temp_dir() {
  char pattern[] = "/tmp/gc2cl-review-cli-XXXXXX";
  const char* dir = mkdtemp(pattern);
  REQUIRE(dir != nullptr);
  return dir;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("run_review translates and writes the page with the run's findings") {
  std::string dir = temp_dir();
  gc2cl::CommandResult r = gc2cl::run_review(k_export, {}, "", dir + "/review.html");
  INFO(r.out);
  REQUIRE(r.exit_code == gc2cl::k_exit_ok);
  std::string html = slurp(dir + "/review.html");
  CHECK(html.find("data-path=\"review_demo.cu\"") != std::string::npos);
  CHECK(html.find("review_demo.cu &rarr; review_demo.cl") != std::string::npos);
  CHECK(html.find(">warp/shuffle</a>") != std::string::npos);  // the unsupported kernel's rule
  CHECK(html.find("<div class=\"card\" id=\"sum-kernels-unsupported\"><b>1</b>") != std::string::npos);
  // Rule descriptions come from the ruleset, not only the report's hit counts.
  CHECK(html.find("warp shuffles (__shfl_down_sync") != std::string::npos);
  // Same input, same page.
  REQUIRE(gc2cl::run_review(k_export, {}, "", dir + "/again.html").exit_code == 0);
  CHECK(slurp(dir + "/again.html") == html);
}

TEST_CASE("run_diff: plain, annotated and coloured views of one translation") {
  gc2cl::CommandResult plain =
      gc2cl::run_diff(k_export, {}, "", gc2cl::Annotate::No, gc2cl::ColorMode::Plain);
  REQUIRE(plain.exit_code == gc2cl::k_exit_ok);
  CHECK(plain.out.rfind("--- a/review_demo.cu\n+++ b/review_demo.cpp\n@@ ", 0) == 0);
  CHECK(plain.out.find("[rules:") == std::string::npos);
  gc2cl::CommandResult annotated =
      gc2cl::run_diff(k_export, {}, "", gc2cl::Annotate::Yes, gc2cl::ColorMode::Plain);
  REQUIRE(annotated.exit_code == gc2cl::k_exit_ok);
  CHECK(annotated.out.find("@@ [rules: generator/launch]") != std::string::npos);
  CHECK(annotated.out.find("\x1b[") == std::string::npos);
  // Annotation only touches hunk headers.
  auto body = [](const std::string& d) {
    std::string out;
    std::istringstream in(d);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("@@ ", 0) != 0) out += line + "\n";
    }
    return out;
  };
  CHECK(body(annotated.out) == body(plain.out));
  gc2cl::CommandResult colour =
      gc2cl::run_diff(k_export, {}, "", gc2cl::Annotate::Yes, gc2cl::ColorMode::Ansi);
  CHECK(colour.out.find("\x1b[33m [rules: generator/launch]\x1b[0m") != std::string::npos);
}

TEST_CASE("write_run_sarif writes the run's diagnostics with ruleset descriptions") {
  std::string dir = temp_dir();
  gc2cl::CommandResult r = gc2cl::run_diff(k_export, {}, "", gc2cl::Annotate::No, gc2cl::ColorMode::Plain);
  REQUIRE_FALSE(r.diagnostics.empty());
  REQUIRE(gc2cl::write_run_sarif(r.diagnostics, {}, k_export, dir + "/run.sarif").empty());
  nlohmann::json log = nlohmann::json::parse(slurp(dir + "/run.sarif"));
  const auto& run = log["runs"][0];
  CHECK(run["results"].size() == r.diagnostics.size());
  CHECK(run["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"]["uri"] == "review_demo.cu");
  bool described = false;
  for (const auto& rule : run["tool"]["driver"]["rules"]) {
    if (rule["id"] == "warp/shuffle") described = rule.contains("shortDescription");
  }
  CHECK(described);
  CHECK_FALSE(gc2cl::write_run_sarif(r.diagnostics, {}, k_export, dir + "/no/such/run.sarif").empty());
}

TEST_CASE("review subcommands fail like translate on bad input, writing nothing") {
  std::string dir = temp_dir();
  gc2cl::CommandResult r = gc2cl::run_review(dir + "/missing-export", {}, "", dir + "/r.html");
  CHECK(r.exit_code == gc2cl::k_exit_invalid);
  CHECK_FALSE(r.diagnostics.empty());
  CHECK_FALSE(std::ifstream(dir + "/r.html").good());
  gc2cl::CommandResult d = gc2cl::run_diff(k_export, {dir + "/no-ruleset", {}}, "",
                                           gc2cl::Annotate::Yes, gc2cl::ColorMode::Plain);
  CHECK(d.exit_code == gc2cl::k_exit_invalid);
  CHECK(d.out.empty());
}
