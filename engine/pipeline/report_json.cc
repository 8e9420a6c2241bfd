#include "pipeline/report_json.h"

#include <algorithm>

#include "pipeline/json_writer.h"

namespace gc2cl {
namespace {

// Appends a decimal number without a temporary string: six per provenance record, and a large
// export has hundreds of thousands of records.
void append_number(std::string* out, std::size_t n) {
  char buf[24];
  char* p = buf + sizeof buf;
  do {
    *--p = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n != 0);
  out->append(p, static_cast<std::size_t>(buf + sizeof buf - p));
}


}  // namespace

std::vector<ProvenanceRecord> provenance_of(const Document& doc) {
  std::vector<ProvenanceRecord> out;
  const std::string& text = doc.text();
  std::size_t scanned = 0;
  int line = 1;
  for (const Segment& s : doc.segments()) {
    if (!s.generated) continue;
    for (; scanned < s.out_begin && scanned < text.size(); ++scanned) {
      if (text[scanned] == '\n') ++line;
    }
    ProvenanceRecord r;
    r.rule = s.rule;
    r.has_source = s.has_source;
    r.source = s.source;
    if (s.has_source) r.source_line = doc.original().line_col(std::min(s.source.begin, doc.original().size())).line;
    r.output = Span{s.out_begin, s.out_end};
    r.output_line = line;
    out.push_back(std::move(r));
  }
  return out;
}

std::string build_report(const std::string& export_name, const Ruleset& ruleset,
                         const TargetProfile& target, const std::vector<FileRecord>& files,
                         const std::vector<KernelRecord>& kernels,
                         const std::vector<Diagnostic>& diagnostics, const RuleHits& hits,
                         const std::vector<EmittedDocument>& docs, int translation_units,
                         const VerificationTime* verification) {
  JsonWriter w;
  std::size_t records = 0;
  for (const EmittedDocument& d : docs) records += d.provenance.size();
  w.reserve(4096 + 400 * kernels.size() + 300 * diagnostics.size() + 200 * records);
  w.begin_object();
  w.key("diagnostics");
  w.begin_array();
  int errors = 0, warnings = 0, notes = 0;
  for (const Diagnostic& d : diagnostics) {
    (d.severity == Severity::Error ? errors : d.severity == Severity::Warning ? warnings : notes)++;
    w.begin_object();
    w.field("code", d.code);
    w.field("col", d.col);
    w.field("file", d.file);
    w.field("hint", d.hint);
    w.field("line", d.line);
    w.field("message", d.message);
    w.field("rule", d.rule);
    w.field("severity", severity_name(d.severity));
    w.end_object();
  }
  w.end_array();
  w.field("export_name", export_name);
  w.key("files");
  w.begin_array();
  for (const FileRecord& f : files) {
    w.begin_object();
    w.field("kind", file_kind_name(f.kind));
    w.key("outputs");
    w.begin_array();
    for (const std::string& o : f.outputs) w.value(o);
    w.end_array();
    w.field("source", f.source);
    w.end_object();
  }
  w.end_array();
  w.field("gc2cl_version", gc2cl_version());
  w.key("kernels");
  w.begin_array();
  int unsupported = 0, unverified = 0;
  for (const KernelRecord& k : kernels) {
    if (k.status == "unverified") ++unverified;
    else if (k.status != "translated") ++unsupported;
    w.begin_object();
    w.field("cl_file", k.cl_file);
    w.field("cuda_name", k.cuda_name);
    w.field("exceeds_target_limits", k.exceeds_target_limits);
    w.field("file", k.file);
    w.field("line", k.line);
    w.field("name", k.name);
    w.field("original_param_count", k.original_param_count);
    w.field("packed", k.packed);
    w.field("param_bytes", k.param_bytes);
    w.field("param_count", k.param_count);
    w.field("reason", k.reason);
    w.field("status", k.status);
    w.end_object();
  }
  w.end_array();
  w.key("provenance");
  w.begin_object();
  std::vector<const EmittedDocument*> sorted;
  for (const EmittedDocument& d : docs) sorted.push_back(&d);
  std::sort(sorted.begin(), sorted.end(),
            [](const EmittedDocument* a, const EmittedDocument* b) { return a->path < b->path; });
  std::string record;
  for (const EmittedDocument* d : sorted) {
    w.key(d->path);
    w.begin_array();
    std::string source_file;
    JsonWriter::append_string(&source_file, d->source_file);
    for (const ProvenanceRecord& r : d->provenance) {
      // Compact, one record per line: a large export has hundreds of thousands of them.
      record.clear();
      record += "{\"output\": {\"begin\": ";
      append_number(&record, r.output.begin);
      record += ", \"end\": ";
      append_number(&record, r.output.end);
      record += ", \"line\": ";
      append_number(&record, static_cast<std::size_t>(r.output_line));
      record += "}, \"rule\": ";
      JsonWriter::append_string(&record, r.rule);
      if (r.has_source) {
        record += ", \"source\": {\"begin\": ";
        append_number(&record, r.source.begin);
        record += ", \"end\": ";
        append_number(&record, r.source.end);
        record += ", \"line\": ";
        append_number(&record, static_cast<std::size_t>(r.source_line));
        record += "}";
      }
      record += ", \"source_file\": ";
      record += source_file;
      record += "}";
      w.raw(record);
    }
    w.end_array();
  }
  w.end_object();
  w.field("report_version", 1);
  w.key("rules");
  w.begin_object();
  for (const auto& [id, n] : hits) w.field(id, n);
  w.end_object();
  w.key("rules_never_fired");
  w.begin_array();
  for (const auto& [id, n] : hits) {
    if (n == 0) w.value(id);
  }
  w.end_array();
  w.field("ruleset", ruleset.name);
  w.key("summary");
  w.begin_object();
  w.field("errors", errors);
  w.field("files", files.size());
  w.field("kernels", kernels.size());
  w.field("kernels_unsupported", unsupported);
  w.field("kernels_unverified", unverified);
  w.field("notes", notes);
  w.field("translation_units", translation_units);
  w.field("warnings", warnings);
  w.end_object();
  w.field("target", target.name);
  if (verification != nullptr) {
    // Counts only: the report is byte-for-byte the same for the same input (tests and checked-in
    // translations rely on it), so the seconds go to the summary line on stdout.
    w.key("verification");
    w.begin_object();
    w.field("cl_builds", verification->cl_builds);
    w.field("cpp_compiles", verification->cpp_compiles);
    w.end_object();
  }
  w.end_object();
  return w.take();
}

}  // namespace gc2cl
