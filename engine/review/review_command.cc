#include "review/review_command.h"

#include <limits.h>
#include <stdlib.h>

#include <cstdio>
#include <fstream>

#include "review/review_html.h"
#include "review/ruleset_info.h"
#include "review/sarif.h"
#include "rules/ruleset.h"

namespace gc2cl {
namespace {

constexpr const char* k_write_failed = "GC2CL-E022";

bool write_atomically(const std::string& path, const std::string& bytes, Diagnostic* error) {
  std::string temp = path + ".gc2cl-tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << bytes;
    out.flush();
    if (!out) {
      std::remove(temp.c_str());
      *error = Diagnostic{k_write_failed, Severity::Error, path, 0, 0, "", "cannot write file", ""};
      return false;
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    *error = Diagnostic{k_write_failed, Severity::Error, path, 0, 0, "", "cannot rename into place", ""};
    return false;
  }
  return true;
}

std::vector<RuleInfo> described(const Ruleset* ruleset) {
  return ruleset == nullptr ? std::vector<RuleInfo>{} : describe_ruleset(*ruleset);
}

}  // namespace

namespace {

ReviewWriteResult write_loaded(ReviewLoadResult loaded, const Ruleset* ruleset,
                               const std::string& html_path, const std::string& verify_report_json) {
  ReviewWriteResult result;
  result.errors = loaded.errors;
  if (!loaded.ok) return result;
  loaded.input.verify_report_json = verify_report_json;
  merge_rule_descriptions(&loaded.input, described(ruleset));
  Diagnostic error;
  if (!write_atomically(html_path, render_review_html(loaded.input), &error)) {
    result.errors.push_back(error);
    return result;
  }
  result.ok = true;
  return result;
}

}  // namespace

ReviewWriteResult write_review_html(const std::string& export_dir, const std::string& out_dir,
                                    const Ruleset* ruleset, const std::string& html_path,
                                    const std::string& verify_report_json) {
  return write_loaded(load_review_input(export_dir, out_dir), ruleset, html_path, verify_report_json);
}

ReviewWriteResult write_review_html(const std::string& export_dir, const std::string& report_json,
                                    const std::vector<OutputFile>& outputs, const Ruleset* ruleset,
                                    const std::string& html_path) {
  return write_loaded(parse_review_report(report_json, export_dir, outputs), ruleset, html_path, "");
}

ReviewWriteResult write_sarif_file(const std::vector<Diagnostic>& diagnostics, const Ruleset* ruleset,
                                   const std::string& tool_version, const std::string& source_root,
                                   const std::string& sarif_path) {
  ReviewWriteResult result;
  std::vector<SarifRule> rules;
  for (const RuleInfo& r : described(ruleset)) rules.push_back({r.id, r.description, r.message});
  SarifOptions options;
  if (!source_root.empty()) {
    char resolved[PATH_MAX];
    if (realpath(source_root.c_str(), resolved) != nullptr) {
      options.source_root_uri = directory_uri(resolved);
    }
  }
  Diagnostic error;
  std::string text = to_sarif(diagnostics, {"gc2cl", tool_version, ""}, rules, options);
  if (!write_atomically(sarif_path, text, &error)) {
    result.errors.push_back(error);
    return result;
  }
  result.ok = true;
  return result;
}

std::string present_diff(const std::string& diff, const std::string& export_dir,
                         const std::string& out_dir, Annotate annotate, ColorMode color,
                         std::vector<Diagnostic>* errors) {
  std::string text = diff;
  if (annotate == Annotate::Yes) {
    ReviewLoadResult loaded = load_review_input(export_dir, out_dir);
    if (loaded.ok) {
      text = annotate_diff_hunks(diff, loaded.input);
    } else if (errors != nullptr) {
      errors->insert(errors->end(), loaded.errors.begin(), loaded.errors.end());
    }
  }
  return colorize_diff(text, color);
}

}  // namespace gc2cl
