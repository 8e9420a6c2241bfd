#include "verify/verify_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

namespace gc2cl {

bool VerifyRecord::all_pass() const {
  if (entries.empty()) return false;
  for (const EntryRecord& e : entries) {
    if (e.status != "pass") return false;
  }
  return true;
}

std::uint64_t RunRecord::values_compared() const {
  std::uint64_t values = 0;
  for (const OutputResult& o : outputs) values += o.comparison.reference_count - o.comparison.undefined;
  return values;
}

std::set<std::string> VerifyRecord::kernels_exercised() const {
  std::set<std::string> launched;
  for (const EntryRecord& e : entries) {
    for (const RunRecord& run : e.runs) {
      for (const std::string& k : run.reference_launches.kernels) {
        if (kernels.count(k) != 0) launched.insert(k);
      }
    }
  }
  return launched;
}

namespace {

// "12.3 ms" / "1.23 s" for a wall time in seconds.
std::string duration_text(double seconds) {
  char buf[32];
  if (seconds < 1) std::snprintf(buf, sizeof buf, "%.3g ms", seconds * 1e3);
  else std::snprintf(buf, sizeof buf, "%.3g s", seconds);
  return buf;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? -1 : n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

nlohmann::json seconds_json(double seconds) {
  return seconds < 0 ? nlohmann::json(nullptr) : nlohmann::json(seconds);
}

nlohmann::json launches_json(const LaunchLog& log) {
  return {{"kernels", log.kernels}, {"last", log.last}};
}

nlohmann::json output_json(const OutputResult& o) {
  const OutputComparison& c = o.comparison;
  nlohmann::json j = {{"name", c.name},
                      {"type", elem_name(c.elem)},
                      {"status", c.pass ? "pass" : "fail"},
                      {"reference_count", c.reference_count},
                      {"translated_count", c.translated_count},
                      {"mismatches", c.mismatches},
                      {"undefined", c.undefined}};
  if (elem_info(c.elem).is_float) {
    j["max_abs_error"] = std::isfinite(c.max_abs_error) ? nlohmann::json(c.max_abs_error)
                                                        : nlohmann::json("inf");
    j["max_ulp_error"] = c.max_ulp_error;
    j["max_reference_error"] = c.max_reference_error;  // the reference's own (directed rounding)
    j["within_accuracy"] = c.within_accuracy;
  }
  if (!c.pass) {
    j["first_index"] = c.first_index;
    j["reference_value"] = c.reference_value;
    j["translated_value"] = c.translated_value;
  }
  nlohmann::json kernels = nlohmann::json::array();
  for (std::size_t i = 0; i < o.kernels.size(); ++i) {
    kernels.push_back({{"name", o.kernels[i].name},
                       {"file", o.kernels[i].file},
                       {"line", o.kernels[i].line},
                       {"status", o.kernel_status[i]}});
  }
  j["kernels"] = kernels;
  return j;
}

std::string kernels_text(const OutputResult& o) {
  if (o.kernels.empty()) return "written by host code";
  std::string s = "written by";
  for (std::size_t i = 0; i < o.kernels.size(); ++i) {
    s += (i ? ", " : " ") + o.kernels[i].name + " (" + o.kernels[i].file + ":" +
         std::to_string(o.kernels[i].line) + ", " + o.kernel_status[i] + ")";
  }
  return s;
}

}  // namespace

std::string verify_report_json(const VerifyRecord& r) {
  nlohmann::json entries = nlohmann::json::array();
  int passed = 0, failed = 0, unsupported = 0, not_compared = 0, errors = 0, runs_passed = 0, runs_failed = 0,
      runs_not_comparable = 0;
  std::uint64_t values = 0;
  std::vector<double> reference_seconds, translated_seconds;
  for (const EntryRecord& e : r.entries) {
    nlohmann::json runs = nlohmann::json::array();
    for (const RunRecord& run : e.runs) {
      nlohmann::json outputs = nlohmann::json::array();
      for (const OutputResult& o : run.outputs) outputs.push_back(output_json(o));
      nlohmann::json j = {{"run", run.run}, {"kind", run.kind},
                          {"status", run.pass ? "pass" : run.not_comparable ? "not_comparable" : "fail"},
                          {"outputs", outputs},
                          {"values_compared", run.values_compared()},
                          {"launches", {{"reference", launches_json(run.reference_launches)},
                                        {"translated", launches_json(run.translated_launches)}}},
                          {"call_seconds", {{"reference", seconds_json(run.reference_seconds)},
                                            {"translated", seconds_json(run.translated_seconds)}}}};
      if (!run.error.empty()) j["error"] = run.error;
      if (!run.coverage_error.empty()) j["coverage_error"] = run.coverage_error;
      values += run.values_compared();
      if (run.reference_seconds >= 0 && run.translated_seconds >= 0) {
        reference_seconds.push_back(run.reference_seconds);
        translated_seconds.push_back(run.translated_seconds);
      }
      runs.push_back(j);
      if (run.not_comparable) ++runs_not_comparable;
      else (run.pass ? runs_passed : runs_failed)++;
    }
    nlohmann::json j = {{"name", e.name}, {"header", e.header}, {"line", e.line},
                        {"status", e.status}, {"runs", runs},
                        {"coverage_search", {{"attempts", e.search_attempts}, {"seconds", e.search_seconds}}}};
    if (!e.reason.empty()) j["reason"] = e.reason;
    entries.push_back(j);
    if (e.status == "pass") ++passed;
    else if (e.status == "fail") ++failed;
    else if (e.status == "unsupported") ++unsupported;
    else if (e.status == "not_compared") ++not_compared;
    else ++errors;
  }
  const std::set<std::string> exercised = r.kernels_exercised();
  std::vector<std::string> not_exercised;
  for (const std::string& k : r.kernels) {
    if (exercised.count(k) == 0) not_exercised.push_back(k);
  }
  nlohmann::json doc = {
      {"verify_report_version", 2},
      {"export", r.export_dir},
      {"ruleset", r.ruleset.empty() ? "gpucoder (built-in)" : r.ruleset},
      {"target", r.target.empty() ? "default" : r.target},
      {"seed", r.seed},
      {"runs", r.runs},
      {"tolerance", {{"ulp", r.tolerance.ulp}, {"rtol", r.tolerance.rtol}, {"accuracy", r.tolerance.accuracy}}},
      {"entry_points", entries},
      {"summary", {{"entry_points", r.entries.size()}, {"passed", passed}, {"failed", failed},
                   {"unsupported", unsupported}, {"not_compared", not_compared}, {"errors", errors}, {"runs_passed", runs_passed},
                   {"runs_failed", runs_failed}, {"runs_not_comparable", runs_not_comparable},
                   {"values_compared", values}, {"kernels_total", r.kernels.size()},
                   {"kernels_exercised", exercised.size()},
                   {"kernels_not_exercised", not_exercised},
                   {"median_call_seconds", {{"reference", seconds_json(median(reference_seconds))},
                                            {"translated", seconds_json(median(translated_seconds))}}},
                   {"all_pass", r.all_pass()}}}};
  // Reasons quote the tail of compiler output, whose cut can split a UTF-8 character (gcc's
  // quotes), and export sources, which need not be UTF-8: neither may abort the report.
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string verify_summary(const VerifyRecord& r, const std::string& report_path) {
  std::ostringstream s;
  int runs = 0, runs_ok = 0, passed = 0;
  std::uint64_t values = 0;
  std::vector<double> reference_seconds, translated_seconds;
  for (const EntryRecord& e : r.entries) {
    if (e.status == "pass") ++passed;
    for (const RunRecord& run : e.runs) {
      values += run.values_compared();
      if (run.reference_seconds >= 0 && run.translated_seconds >= 0) {
        reference_seconds.push_back(run.reference_seconds);
        translated_seconds.push_back(run.translated_seconds);
      }
    }
    if (e.runs.empty()) {
      s << "verify " << e.name << ": " << e.status << (e.reason.empty() ? "" : ": " + e.reason) << "\n";
    }
    for (const RunRecord& run : e.runs) {
      ++runs;
      if (run.pass) ++runs_ok;
      s << "verify " << e.name << " run " << run.run << " (" << run.kind;
      if (run.kind != "user") s << ", seed " << r.seed;
      s << "): " << (run.pass ? "pass" : run.not_comparable ? "not compared" : "FAIL");
      if (!run.error.empty()) s << ": " << run.error;
      if (!run.coverage_error.empty()) s << (run.error.empty() ? ": " : "; ") << run.coverage_error;
      if (run.pass) {
        std::uint64_t undefined = 0;
        for (const OutputResult& o : run.outputs) undefined += o.comparison.undefined;
        s << " (" << run.outputs.size() << " outputs, " << run.values_compared() << " values";
        if (undefined != 0) s << "; " << undefined << " never written on the device, not compared";
        s << ")";
      }
      if (run.error.empty()) {
        const std::size_t n = run.reference_launches.kernels.size();
        s << "; " << n << (n == 1 ? " kernel" : " kernels") << " launched";
        if (run.reference_seconds >= 0 && run.translated_seconds >= 0) {
          s << "; call " << duration_text(run.reference_seconds) << " reference, "
            << duration_text(run.translated_seconds) << " translated";
        }
      }
      s << "\n";
      for (const OutputResult& o : run.outputs) {
        const OutputComparison& c = o.comparison;
        if (c.pass) continue;
        s << "  " << c.name << "[" << c.first_index << "]: reference " << c.reference_value
          << ", translated " << c.translated_value << "; " << c.mismatches << " of "
          << c.reference_count << " differ";
        if (elem_info(c.elem).is_float) {
          s << ", max abs error " << c.max_abs_error << ", max " << c.max_ulp_error << " ulp";
          if (r.tolerance.rtol <= 0.0 && r.tolerance.accuracy > 0.0) {
            s << " (the reference's own rounding error there: up to " << c.max_reference_error << ")";
          }
        }
        s << "; " << kernels_text(o) << "\n";
      }
    }
  }
  const std::size_t exercised = r.kernels_exercised().size();
  const std::size_t percent = r.kernels.empty() ? 0 : exercised * 100 / r.kernels.size();  // floor
  s << "verify: " << passed << "/" << r.entries.size() << " entry points pass, " << runs_ok << "/"
    << runs << " runs; kernels exercised " << exercised << "/" << r.kernels.size() << " (" << percent
    << "%); " << values << " values compared";
  if (!reference_seconds.empty()) {
    s << "; entry-point call (median of " << reference_seconds.size() << ") "
      << duration_text(median(reference_seconds)) << " reference (CPU), "
      << duration_text(median(translated_seconds)) << " translated (OpenCL)";
  }
  s << "; report: " << report_path << "\n";
  return s.str();
}

}  // namespace gc2cl
