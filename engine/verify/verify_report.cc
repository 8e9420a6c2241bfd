#include "verify/verify_report.h"

#include <cmath>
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

namespace {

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
  int passed = 0, failed = 0, unsupported = 0, errors = 0, runs_passed = 0, runs_failed = 0,
      runs_not_comparable = 0;
  for (const EntryRecord& e : r.entries) {
    nlohmann::json runs = nlohmann::json::array();
    for (const RunRecord& run : e.runs) {
      nlohmann::json outputs = nlohmann::json::array();
      for (const OutputResult& o : run.outputs) outputs.push_back(output_json(o));
      nlohmann::json j = {{"run", run.run}, {"kind", run.kind},
                          {"status", run.pass ? "pass" : run.not_comparable ? "not_comparable" : "fail"},
                          {"outputs", outputs}};
      if (!run.error.empty()) j["error"] = run.error;
      runs.push_back(j);
      if (run.not_comparable) ++runs_not_comparable;
      else (run.pass ? runs_passed : runs_failed)++;
    }
    nlohmann::json j = {{"name", e.name}, {"header", e.header}, {"line", e.line},
                        {"status", e.status}, {"runs", runs}};
    if (!e.reason.empty()) j["reason"] = e.reason;
    entries.push_back(j);
    if (e.status == "pass") ++passed;
    else if (e.status == "fail") ++failed;
    else if (e.status == "unsupported") ++unsupported;
    else ++errors;
  }
  nlohmann::json doc = {
      {"verify_report_version", 1},
      {"export", r.export_dir},
      {"ruleset", r.ruleset.empty() ? "gpucoder (built-in)" : r.ruleset},
      {"target", r.target.empty() ? "default" : r.target},
      {"seed", r.seed},
      {"runs", r.runs},
      {"tolerance", {{"ulp", r.tolerance.ulp}, {"rtol", r.tolerance.rtol}}},
      {"entry_points", entries},
      {"summary", {{"entry_points", r.entries.size()}, {"passed", passed}, {"failed", failed},
                   {"unsupported", unsupported}, {"errors", errors}, {"runs_passed", runs_passed},
                   {"runs_failed", runs_failed}, {"runs_not_comparable", runs_not_comparable},
                   {"all_pass", r.all_pass()}}}};
  // Reasons quote the tail of compiler output, whose cut can split a UTF-8 character (gcc's
  // quotes), and export sources, which need not be UTF-8: neither may abort the report.
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string verify_summary(const VerifyRecord& r, const std::string& report_path) {
  std::ostringstream s;
  int runs = 0, runs_ok = 0, passed = 0;
  for (const EntryRecord& e : r.entries) {
    if (e.status == "pass") ++passed;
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
      if (run.pass) {
        std::uint64_t values = 0, undefined = 0;
        for (const OutputResult& o : run.outputs) {
          values += o.comparison.reference_count - o.comparison.undefined;
          undefined += o.comparison.undefined;
        }
        s << " (" << run.outputs.size() << " outputs, " << values << " values";
        if (undefined != 0) s << "; " << undefined << " never written on the device, not compared";
        s << ")";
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
        }
        s << "; " << kernels_text(o) << "\n";
      }
    }
  }
  s << "verify: " << passed << "/" << r.entries.size() << " entry points pass, " << runs_ok << "/"
    << runs << " runs; report: " << report_path << "\n";
  return s.str();
}

}  // namespace gc2cl
