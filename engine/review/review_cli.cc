#include "review/review_cli.h"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "rules/ruleset.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

constexpr const char* k_write_failed = "GC2CL-E022";

// A private folder for one translation, removed when it goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "gc2cl-review-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) m_path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    if (!m_path.empty()) fs::remove_all(m_path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return m_path; }

 private:
  std::string m_path;
};

std::unique_ptr<Ruleset> load_choice(const RulesetChoice& rules) {
  RulesetLoadResult r = load_ruleset(rules.ruleset_dir.empty() ? builtin_ruleset_dir() : rules.ruleset_dir,
                                     rules.extra_rules);
  return r.ok() ? std::move(r.ruleset) : nullptr;
}

// Translates into TEMP/out (and TEMP/diff when asked). A result with exit code 2 or 4 means no
// usable out-dir; 0 and 3 (strict) leave one.
CommandResult translate_into(const TempDir& temp, const std::string& export_dir,
                             const RulesetChoice& rules, const std::string& target, bool with_diff) {
  if (temp.path().empty()) {
    CommandResult r;
    r.exit_code = k_exit_write;
    r.diagnostics.push_back(Diagnostic{k_write_failed, Severity::Error, "", 0, 0, "",
                                       "cannot create a temporary folder", "set TMPDIR"});
    return r;
  }
  TranslateOptions options;
  options.export_dir = export_dir;
  options.out_dir = temp.path() + "/out";
  options.rules = rules;
  options.target = target;
  if (with_diff) options.diff_path = temp.path() + "/diff";
  return run_translate(options);
}

bool usable(const CommandResult& r) { return r.exit_code == k_exit_ok || r.exit_code == k_exit_strict; }

}  // namespace

CommandResult run_review(const std::string& export_dir, const RulesetChoice& rules,
                         const std::string& target, const std::string& html_path,
                         const std::string& verify_report) {
  std::string verify_json;
  if (!verify_report.empty()) {
    std::ifstream in(verify_report, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) {
      CommandResult bad;
      bad.diagnostics.push_back({"GC2CL-E020", Severity::Error, verify_report, 0, 0, "",
                                 "cannot read the verify report", ""});
      bad.exit_code = k_exit_invalid;
      return bad;
    }
    verify_json = text.str();
  } else {
    // A verify-report.json here, made for this export, is shown as well.
    std::ifstream in("verify-report.json", std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
    if (j.is_object() && j.value("export", std::string()) == export_dir) verify_json = text.str();
  }
  TempDir temp;
  CommandResult result = translate_into(temp, export_dir, rules, target, false);
  if (!usable(result)) return result;
  std::unique_ptr<Ruleset> ruleset = load_choice(rules);
  ReviewWriteResult page =
      write_review_html(export_dir, temp.path() + "/out", ruleset.get(), html_path, verify_json);
  result.diagnostics.insert(result.diagnostics.end(), page.errors.begin(), page.errors.end());
  if (!page.ok) {
    result.exit_code = k_exit_write;
    result.out = "gc2cl: review page not written\n";
    return result;
  }
  result.out = "gc2cl: wrote review page " + html_path + "\n";
  return result;
}

CommandResult run_diff(const std::string& export_dir, const RulesetChoice& rules,
                       const std::string& target, Annotate annotate, ColorMode color) {
  TempDir temp;
  CommandResult result = translate_into(temp, export_dir, rules, target, true);
  if (!usable(result)) return result;
  std::ifstream in(temp.path() + "/diff", std::ios::binary);
  std::stringstream diff;
  diff << in.rdbuf();
  result.out = present_diff(diff.str(), export_dir, temp.path() + "/out", annotate, color,
                            &result.diagnostics);
  return result;
}

std::string write_run_sarif(const std::vector<Diagnostic>& diagnostics, const RulesetChoice& rules,
                            const std::string& export_dir, const std::string& sarif_path) {
  std::unique_ptr<Ruleset> ruleset = load_choice(rules);
  ReviewWriteResult r = write_sarif_file(diagnostics, ruleset.get(), gc2cl_version(), export_dir, sarif_path);
  return r.ok ? "" : r.errors.at(0).message + ": " + sarif_path;
}

}  // namespace gc2cl
