// gc2cl-report.json: the record of one translation (diagnostics, files, kernels, provenance of
// every generated run, rule hits, summary, the builds verification made), written with JsonWriter
// in sorted key order so that the same input gives the same bytes.
#pragma once
#include <string>
#include <vector>

#include "cuda_split.h"
#include "diagnostic.h"
#include "pipeline/inventory.h"
#include "pipeline/translate.h"
#include "rules/apply.h"
#include "rules/document.h"
#include "rules/ruleset.h"
#include "target_profile.h"

namespace gc2cl {

// Generated runs of one output document, for the report.
struct ProvenanceRecord {
  std::string rule;
  bool has_source = false;
  Span source;
  int source_line = 0;
  Span output;
  int output_line = 0;
};

struct EmittedDocument {
  std::string path;
  std::string source_file;
  std::vector<ProvenanceRecord> provenance;
};

std::vector<ProvenanceRecord> provenance_of(const Document& doc);

// One inventory entry and what it became.
struct FileRecord {
  std::string source;
  FileKind kind;
  std::vector<std::string> outputs;
};

// `verification` null: nothing was verified, the report has no "verification" object.
std::string build_report(const std::string& export_name, const Ruleset& ruleset,
                         const TargetProfile& target, const std::vector<FileRecord>& files,
                         const std::vector<KernelRecord>& kernels,
                         const std::vector<Diagnostic>& diagnostics, const RuleHits& hits,
                         const std::vector<EmittedDocument>& docs, int translation_units,
                         const VerificationTime* verification); 
}  // namespace gc2cl
