// Reads gc2cl-report.json back into a ReviewInput. nlohmann-json stays inside this file and
// sarif.cc; every exception it can throw is caught here and becomes a Diagnostic.
#include "review/review_input.h"

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "file_bytes.h"

namespace gc2cl {
namespace {

using nlohmann::json;

// Not in rules/error_codes.h yet (owned by the engine): a report that is not what we expect.
constexpr const char* k_input_code = "GC2CL-E020";
constexpr const char* k_bad_report = "GC2CL-E050";

Diagnostic error(std::string code, std::string file, std::string message, std::string hint = "") {
  Diagnostic d;
  d.code = std::move(code);
  d.severity = Severity::Error;
  d.file = std::move(file);
  d.rule = "review";
  d.message = std::move(message);
  d.hint = std::move(hint);
  return d;
}


std::string join_path(const std::string& dir, const std::string& rel) {
  if (dir.empty()) return rel;
  if (dir.back() == '/') return dir + rel;
  return dir + "/" + rel;
}

// Report paths must stay inside their folder: relative, no "..", no empty component tricks.
bool is_safe_relative(const std::string& path) {
  if (path.empty() || path.front() == '/') return false;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t slash = path.find('/', start);
    if (slash == std::string::npos) slash = path.size();
    if (path.compare(start, slash - start, "..") == 0 && slash - start == 2) return false;
    start = slash + 1;
  }
  return true;
}

std::string string_field(const json& object, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    auto it = object.find(name);
    if (it != object.end() && it->is_string()) return it->get<std::string>();
  }
  return "";
}

int int_field(const json& object, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    auto it = object.find(name);
    if (it != object.end() && it->is_number_integer()) return it->get<int>();
  }
  return 0;
}

bool bool_field(const json& object, const char* name) {
  auto it = object.find(name);
  return it != object.end() && it->is_boolean() && it->get<bool>();
}

// A span is written as [begin, end] or {"begin": b, "end": e}; anything else is "no span".
bool parse_span(const json& value, Span* span) {
  if (value.is_array() && value.size() == 2 && value[0].is_number_unsigned() &&
      value[1].is_number_unsigned()) {
    span->begin = value[0].get<std::size_t>();
    span->end = value[1].get<std::size_t>();
    return span->begin <= span->end;
  }
  if (value.is_object() && value.contains("begin") && value.contains("end") &&
      value["begin"].is_number_unsigned() && value["end"].is_number_unsigned()) {
    span->begin = value["begin"].get<std::size_t>();
    span->end = value["end"].get<std::size_t>();
    return span->begin <= span->end;
  }
  return false;
}

Severity parse_severity(const std::string& name) {
  if (name == "note") return Severity::Note;
  if (name == "warning") return Severity::Warning;
  return Severity::Error;
}

// One provenance record, in the report's shape (rulesets/README.md, "gc2cl-report.json"):
// {"rule", "source": {"begin","end"}, "output": {"begin","end"}} or with [begin, end] arrays or
// *_span keys. `output_path` is filled when the record names its output file. A record without a
// source span (generated text standing for no source bytes) gets `*has_source = false`.
bool parse_provenance(const json& record, ProvenanceEntry* entry, std::string* output_path,
                      bool* has_source) {
  if (!record.is_object()) return false;
  entry->rule = string_field(record, {"rule", "rule_id", "generator"});
  *output_path = string_field(record, {"output_file", "output", "out"});
  const json* source = nullptr;
  const json* output = nullptr;
  for (const char* name : {"source_span", "source", "src"}) {
    if (record.contains(name) && !record[name].is_string() && !record[name].is_null()) {
      source = &record[name];
    }
  }
  for (const char* name : {"output_span", "output", "out_span", "dest"}) {
    if (record.contains(name) && !record[name].is_string()) output = &record[name];
  }
  if (output == nullptr || !parse_span(*output, &entry->output)) return false;
  *has_source = source != nullptr;
  return source == nullptr || parse_span(*source, &entry->source);
}

struct Loader {
  std::string export_dir;
  std::string out_dir;
  const std::vector<OutputFile>* in_memory = nullptr;  // outputs not on disk
  ReviewLoadResult result;

  void fail(std::string message, std::string hint = "") {
    result.ok = false;
    result.errors.push_back(error(k_bad_report, "gc2cl-report.json", std::move(message),
                                  std::move(hint)));
  }

  bool load_output(const std::string& rel, std::string* text) {
    if (in_memory == nullptr) return load_text(out_dir, rel, text);
    for (const OutputFile& f : *in_memory) {
      if (f.relative_path == rel) {
        *text = f.bytes;
        return true;
      }
    }
    result.errors.push_back(error(k_input_code, rel, "output named by the report is not in the translation"));
    result.ok = false;
    return false;
  }

  bool load_text(const std::string& dir, const std::string& rel, std::string* text) {
    if (!is_safe_relative(rel)) {
      fail("path '" + rel + "' leaves its folder");
      return false;
    }
    std::string path = join_path(dir, rel);
    if (!read_file(path, text)) {
      result.errors.push_back(error(k_input_code, path, "cannot read file named by the report"));
      result.ok = false;
      return false;
    }
    return true;
  }

  void read_header(const json& report) {
    ReviewInput& in = result.input;
    if (report.contains("tool") && report["tool"].is_object()) {
      std::string name = string_field(report["tool"], {"name"});
      if (!name.empty()) in.tool_name = name;
      in.tool_version = string_field(report["tool"], {"version"});
    }
    if (in.tool_version.empty()) in.tool_version = string_field(report, {"version", "gc2cl_version"});
    in.export_name = string_field(report, {"export_name", "export"});
    if (auto slash = in.export_name.find_last_of('/');
        slash != std::string::npos && slash + 1 < in.export_name.size()) {
      in.export_name = in.export_name.substr(slash + 1);
    }
    if (report.contains("target") && report["target"].is_object()) {
      in.target = string_field(report["target"], {"name"});
    } else {
      in.target = string_field(report, {"target"});
    }
  }

  void read_files(const json& report, std::map<std::string, EmittedText*>* by_output) {
    if (!report.contains("files")) return;
    const json& files = report["files"];
    if (!files.is_array()) return fail("'files' is not a list");
    for (const json& entry : files) {
      if (!entry.is_object()) return fail("an entry of 'files' is not an object");
      ReviewFile file;
      file.source_path = string_field(entry, {"source", "path", "input"});
      file.kind = string_field(entry, {"kind", "class", "classification"});
      if (file.source_path.empty()) return fail("an entry of 'files' names no source");
      // A symlink is reported, never followed (GC2CL-W025): do not read through it either.
      if (file.kind != "symlink" && !load_text(export_dir, file.source_path, &file.original)) continue;
      const json* outputs = nullptr;
      for (const char* name : {"outputs", "emitted", "output"}) {
        if (entry.contains(name)) outputs = &entry[name];
      }
      if (outputs != nullptr && outputs->is_string()) {
        EmittedText text;
        text.relative_path = outputs->get<std::string>();
        file.outputs.push_back(std::move(text));
      } else if (outputs != nullptr && outputs->is_array()) {
        for (const json& output : *outputs) {
          EmittedText text;
          if (output.is_string()) {
            text.relative_path = output.get<std::string>();
          } else if (output.is_object()) {
            text.relative_path = string_field(output, {"path", "file", "output"});
            if (output.contains("provenance")) add_records(output["provenance"], &text);
          }
          if (text.relative_path.empty()) return fail("an output of '" + file.source_path +
                                                      "' has no path");
          file.outputs.push_back(std::move(text));
        }
      }
      for (EmittedText& text : file.outputs) {
        load_output(text.relative_path, &text.text);
      }
      result.input.files.push_back(std::move(file));
    }
    for (ReviewFile& file : result.input.files) {
      for (EmittedText& text : file.outputs) (*by_output)[text.relative_path] = &text;
    }
  }

  // Appends a list of records to `text`. A record without a source span is an insertion where
  // the previous record's source ended.
  void add_records(const json& list, EmittedText* text) {
    if (!list.is_array()) return fail("provenance of '" + text->relative_path + "' is not a list");
    for (const json& record : list) {
      ProvenanceEntry p;
      std::string ignored;
      bool has_source = true;
      if (!parse_provenance(record, &p, &ignored, &has_source)) {
        return fail("a provenance record of '" + text->relative_path + "' has no output span");
      }
      if (!has_source) {
        std::size_t at = text->provenance.empty() ? 0 : text->provenance.back().source.end;
        p.source = Span{at, at};
      }
      text->provenance.push_back(p);
    }
  }

  void read_provenance(const json& report, const std::map<std::string, EmittedText*>& by_output) {
    if (!report.contains("provenance")) return;
    const json& list = report["provenance"];
    if (list.is_object()) {
      // {"a.cl": [records...], ...}: the report's documented shape.
      for (auto it = list.begin(); it != list.end(); ++it) {
        auto target = by_output.find(it.key());
        if (target == by_output.end()) {
          return fail("provenance names '" + it.key() + "', which no file lists as an output");
        }
        add_records(it.value(), target->second);
      }
      return;
    }
    if (!list.is_array()) return fail("'provenance' is neither a list nor an object");
    for (const json& record : list) {
      std::string output_path;
      if (record.is_object()) output_path = string_field(record, {"output_file", "output"});
      auto target = by_output.find(output_path);
      if (target == by_output.end()) {
        return fail("a provenance record names output '" + output_path + "', which no file lists");
      }
      add_records(json::array({record}), target->second);
    }
  }

  void read_kernels(const json& report) {
    if (!report.contains("kernels") || !report["kernels"].is_array()) return;
    for (const json& k : report["kernels"]) {
      if (!k.is_object()) continue;
      KernelRecord r;
      r.name = string_field(k, {"name"});
      r.cuda_name = string_field(k, {"cuda_name"});
      r.file = string_field(k, {"file", "source"});
      r.line = int_field(k, {"line"});
      r.cl_file = string_field(k, {"cl_file"});
      r.status = string_field(k, {"status"});
      r.reason = string_field(k, {"reason"});
      r.param_count = int_field(k, {"param_count", "args"});
      r.param_bytes = int_field(k, {"param_bytes", "arg_bytes"});
      r.original_param_count = int_field(k, {"original_param_count"});
      r.packed = bool_field(k, "packed");
      r.exceeds_target_limits = bool_field(k, "exceeds_target_limits");
      result.input.kernels.push_back(std::move(r));
    }
  }

  void read_diagnostics(const json& report) {
    if (!report.contains("diagnostics") || !report["diagnostics"].is_array()) return;
    for (const json& d : report["diagnostics"]) {
      if (!d.is_object()) continue;
      Diagnostic diag;
      diag.code = string_field(d, {"code"});
      diag.severity = parse_severity(string_field(d, {"severity"}));
      diag.file = string_field(d, {"file"});
      diag.line = int_field(d, {"line"});
      diag.col = int_field(d, {"col", "column"});
      diag.rule = string_field(d, {"rule"});
      diag.message = string_field(d, {"message"});
      diag.hint = string_field(d, {"hint"});
      result.input.diagnostics.push_back(std::move(diag));
    }
  }

  // Rules come as a list of objects, or as hit counts under "rule_hits" / "rules_fired".
  void read_rules(const json& report) {
    std::map<std::string, RuleInfo> rules;
    if (report.contains("rules") && report["rules"].is_array()) {
      for (const json& r : report["rules"]) {
        if (!r.is_object()) continue;
        RuleInfo info;
        info.id = string_field(r, {"id"});
        if (info.id.empty()) continue;
        info.hits = int_field(r, {"hits", "count"});
        info.description = string_field(r, {"description"});
        info.status = string_field(r, {"status"});
        info.message = string_field(r, {"message"});
        rules[info.id] = info;
      }
    }
    for (const char* name : {"rule_hits", "rules_fired", "rules"}) {
      if (!report.contains(name) || !report[name].is_object()) continue;
      for (auto it = report[name].begin(); it != report[name].end(); ++it) {
        RuleInfo& info = rules[it.key()];
        info.id = it.key();
        if (it.value().is_number_integer()) {
          info.hits = it.value().get<int>();
        } else if (it.value().is_object()) {
          info.hits = int_field(it.value(), {"hits", "count"});
          if (info.description.empty()) info.description = string_field(it.value(), {"description"});
          if (info.status.empty()) info.status = string_field(it.value(), {"status"});
          if (info.message.empty()) info.message = string_field(it.value(), {"message"});
        }
      }
    }
    // Generators and rules seen only in provenance still get a row, with their counted edits.
    std::map<std::string, int> edits;
    for (const ReviewFile& file : result.input.files) {
      for (const EmittedText& text : file.outputs) {
        for (const ProvenanceEntry& p : text.provenance) {
          if (!p.rule.empty()) ++edits[p.rule];
        }
      }
    }
    for (const auto& [id, count] : edits) {
      if (rules.count(id) == 0) {
        rules[id].id = id;
        rules[id].hits = count;
      }
    }
    for (auto& [id, info] : rules) result.input.rules.push_back(info);
  }
};

ReviewLoadResult parse_with(Loader loader, const std::string& report_json) {
  loader.result.ok = true;
  json report;
  try {
    report = json::parse(report_json);
  } catch (const json::exception& e) {
    loader.fail(std::string("not valid JSON: ") + e.what());
    return loader.result;
  }
  if (!report.is_object()) {
    loader.fail("the report is not a JSON object");
    return loader.result;
  }
  try {
    std::map<std::string, EmittedText*> by_output;
    loader.read_header(report);
    loader.read_files(report, &by_output);
    loader.read_provenance(report, by_output);
    loader.read_kernels(report);
    loader.read_diagnostics(report);
    loader.read_rules(report);
  } catch (const json::exception& e) {
    loader.fail(std::string("unexpected report shape: ") + e.what());
  }
  // Provenance entries pointing outside their texts would make every consumer guard; drop them here.
  for (ReviewFile& file : loader.result.input.files) {
    for (EmittedText& text : file.outputs) {
      auto outside = [&](const ProvenanceEntry& p) {
        return p.source.end > file.original.size() || p.output.end > text.text.size();
      };
      std::size_t before = text.provenance.size();
      text.provenance.erase(std::remove_if(text.provenance.begin(), text.provenance.end(), outside),
                            text.provenance.end());
      if (text.provenance.size() != before) {
        loader.fail("provenance of '" + text.relative_path + "' has spans outside its texts",
                    "was the out-dir edited after translation?");
      }
    }
  }
  return loader.result;
}

}  // namespace

ReviewLoadResult parse_review_report(const std::string& report_json, const std::string& export_dir,
                                     const std::string& out_dir) {
  Loader loader;
  loader.export_dir = export_dir;
  loader.out_dir = out_dir;
  return parse_with(std::move(loader), report_json);
}

ReviewLoadResult parse_review_report(const std::string& report_json, const std::string& export_dir,
                                     const std::vector<OutputFile>& outputs) {
  Loader loader;
  loader.export_dir = export_dir;
  loader.in_memory = &outputs;
  return parse_with(std::move(loader), report_json);
}

void merge_rule_descriptions(ReviewInput* input, const std::vector<RuleInfo>& described) {
  std::map<std::string, RuleInfo> rules;
  for (const RuleInfo& r : input->rules) rules[r.id] = r;
  // The report lists every rule it applied; an id it lacks is a leftover check (or the report has
  // no rule list): add it when diagnostics name it, counting them, or when nothing was listed.
  std::map<std::string, int> diagnosed;
  for (const Diagnostic& d : input->diagnostics) ++diagnosed[d.rule];
  bool listed = !rules.empty();
  for (const RuleInfo& d : described) {
    auto it = rules.find(d.id);
    if (it == rules.end()) {
      if (listed && diagnosed.count(d.id) == 0) continue;
      RuleInfo info = d;
      info.hits = diagnosed.count(d.id) != 0 ? diagnosed[d.id] : 0;
      rules.emplace(d.id, info);
      continue;
    }
    if (!d.description.empty()) it->second.description = d.description;
    if (!d.status.empty()) it->second.status = d.status;
    if (!d.message.empty()) it->second.message = d.message;
  }
  input->rules.clear();
  for (auto& [id, info] : rules) input->rules.push_back(std::move(info));
}

ReviewLoadResult load_review_input(const std::string& export_dir, const std::string& out_dir,
                                   const std::string& report_path) {
  std::string path = report_path.empty() ? join_path(out_dir, "gc2cl-report.json") : report_path;
  std::string text;
  if (!read_file(path, &text)) {
    ReviewLoadResult result;
    result.errors.push_back(error(k_input_code, path, "cannot read the translation report",
                                  "run `gc2cl translate EXPORT -o OUT` first"));
    return result;
  }
  return parse_review_report(text, export_dir, out_dir);
}

}  // namespace gc2cl
