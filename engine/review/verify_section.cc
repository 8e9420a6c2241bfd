#include "review/verify_section.h"

#include <nlohmann/json.hpp>

#include "review/review_html.h"

namespace gc2cl {

namespace {

std::string str(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}
std::string num(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].dump() : "";
}

}  // namespace

std::string render_verify_section(const std::string& verify_report_json) {
  std::string out = "<section id=\"verify\"><h2>Verify</h2>";
  const nlohmann::json r = nlohmann::json::parse(verify_report_json, nullptr, false);
  if (!r.is_object() || !r.contains("entry_points") || !r["entry_points"].is_array()) {
    return out + "<p class=\"bad\">verify-report.json is malformed</p></section>\n";
  }
  const nlohmann::json summary = r.value("summary", nlohmann::json::object());
  const bool all_pass = summary.value("all_pass", false);
  out += "<p id=\"verify-verdict\" class=\"" + std::string(all_pass ? "ok" : "bad") + "\">" +
         (all_pass ? "every entry point passes every run" : "not every entry point passes") +
         " &middot; seed " + html_escape(num(r, "seed")) + ", target " + html_escape(str(r, "target")) +
         "</p>";
  // Coverage beside the verdict (verify_report_version 2): a pass that ran few kernels or compared
  // few values is a weak one.
  if (summary.contains("kernels_total")) {
    out += "<p id=\"verify-coverage\">kernels exercised " + html_escape(num(summary, "kernels_exercised")) +
           " / " + html_escape(num(summary, "kernels_total")) + " &middot; " +
           html_escape(num(summary, "values_compared")) + " values compared</p>";
  }
  out += "<table><tr><th>entry point</th><th>status</th><th>runs passed</th><th>details</th></tr>";
  for (const nlohmann::json& e : r["entry_points"]) {
    if (!e.is_object()) continue;
    int runs = 0, passed = 0;
    std::string details = html_escape(str(e, "reason"));
    for (const nlohmann::json& run : e.value("runs", nlohmann::json::array())) {
      ++runs;
      if (str(run, "status") == "pass") {
        ++passed;
        continue;
      }
      details += "<div>run " + html_escape(num(run, "run")) + " (" + html_escape(str(run, "kind")) +
                 "): " + html_escape(str(run, "error")) + html_escape(str(run, "coverage_error"));
      for (const nlohmann::json& o : run.value("outputs", nlohmann::json::array())) {
        if (str(o, "status") == "pass") continue;
        details += " <code>" + html_escape(str(o, "name")) + "[" + html_escape(num(o, "first_index")) +
                   "]</code> reference " + html_escape(str(o, "reference_value")) + ", translated " +
                   html_escape(str(o, "translated_value")) + " (" + html_escape(num(o, "mismatches")) +
                   " differ)";
        for (const nlohmann::json& k : o.value("kernels", nlohmann::json::array())) {
          details += "; written by <code>" + html_escape(str(k, "name")) + "</code> (" +
                     html_escape(str(k, "file")) + ":" + html_escape(num(k, "line")) + ")";
        }
      }
      details += "</div>";
    }
    out += "<tr><td><code>" + html_escape(str(e, "name")) + "</code></td><td>" +
           html_escape(str(e, "status")) + "</td><td>" + std::to_string(passed) + " / " +
           std::to_string(runs) + "</td><td>" + details + "</td></tr>";
  }
  return out + "</table></section>\n";
}

}  // namespace gc2cl
