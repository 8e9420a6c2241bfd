// Fuzz target: rule application. A fixed small ruleset (tests/fuzz/rule_apply_ruleset, every hole
// kind, maps, conditions, inside, sees, repeat, report-only, overlapping rules) is applied to an
// arbitrary source, the way the pipeline does it: the source as a host document (a header), and
// the host and device documents split_cuda_tu makes of it (so the translator's split runs on the
// same bytes), then the leftover scan. Besides "no crash, no sanitizer report" it checks:
//   - provenance: segments tile the output text in order, and every copied segment's bytes are
//     exactly the original bytes it points at, inside the original;
//   - a failed application carries an error diagnostic, and every diagnostic is located;
//   - determinism: applying again gives the same text and diagnostics.
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "cuda_split.h"
#include "fuzz_check.h"
#include "rules/apply.h"
#include "rules/ruleset.h"
#include "source_text.h"
#include "structure.h"

#ifndef GC2CL_FUZZ_DIR
#error GC2CL_FUZZ_DIR must name tests/fuzz
#endif

namespace {

std::unique_ptr<gc2cl::Ruleset> g_ruleset;

void check_document(const gc2cl::Document& doc) {
  const std::string& text = doc.text();
  const std::string& original = doc.original().bytes();
  std::size_t pos = 0;
  for (const gc2cl::Segment& s : doc.segments()) {
    FUZZ_CHECK(s.out_begin == pos, "segments tile the text without gaps");
    FUZZ_CHECK(s.out_end >= s.out_begin && s.out_end <= text.size(), "segment inside the text");
    pos = s.out_end;
    if (!s.generated) {
      FUZZ_CHECK(s.source.begin <= s.source.end && s.source.end <= original.size(),
                 "a copy segment points inside the original");
      FUZZ_CHECK(s.source.size() == s.out_end - s.out_begin, "a copy keeps its length");
      FUZZ_CHECK(text.compare(s.out_begin, s.out_end - s.out_begin, original, s.source.begin,
                              s.source.size()) == 0,
                 "a copy segment's bytes are the original's");
    } else if (s.has_source) {
      FUZZ_CHECK(s.source.begin <= s.source.end && s.source.end <= original.size(),
                 "a generated segment's source span lies in the original");
    }
  }
  FUZZ_CHECK(pos == text.size(), "segments cover the whole text");
}

void check_diagnostics(const std::vector<gc2cl::Diagnostic>& diagnostics) {
  for (const gc2cl::Diagnostic& d : diagnostics) {
    FUZZ_CHECK(!d.code.empty(), "a diagnostic has a code");
    FUZZ_CHECK(!d.file.empty(), "a diagnostic names a file");
    FUZZ_CHECK(d.line >= 1 && d.col >= 1, "a diagnostic is located");
    FUZZ_CHECK(!gc2cl::format_diagnostic(d).empty(), "a diagnostic formats");
  }
}

void apply_and_check(const gc2cl::RuleEngine& engine, const gc2cl::Document& doc,
                     gc2cl::Scope scope) {
  check_document(doc);
  gc2cl::RuleHits hits;
  gc2cl::ApplyOutcome out = engine.apply(doc, scope, &hits);
  check_document(out.document);
  check_diagnostics(out.diagnostics);
  if (out.failed) {
    bool has_error = false;
    for (const gc2cl::Diagnostic& d : out.diagnostics) has_error |= d.severity == gc2cl::Severity::Error;
    FUZZ_CHECK(has_error, "a failed application reports an error");
  }
  for (const auto& [id, n] : hits) FUZZ_CHECK(n >= 0, "hit counts are not negative");
  const std::vector<gc2cl::Diagnostic> leftovers = engine.scan_leftovers(out.document, scope);
  check_diagnostics(leftovers);

  gc2cl::RuleHits hits2;
  gc2cl::ApplyOutcome again = engine.apply(doc, scope, &hits2);
  FUZZ_CHECK(again.document.text() == out.document.text(), "application is deterministic");
  FUZZ_CHECK(again.diagnostics.size() == out.diagnostics.size(), "same diagnostics again");
  FUZZ_CHECK(again.failed == out.failed, "same outcome again");
  FUZZ_CHECK(hits2 == hits, "same hit counts again");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  gc2cl::RulesetLoadResult loaded =
      gc2cl::load_ruleset(std::string(GC2CL_FUZZ_DIR) + "/rule_apply_ruleset", {});
  if (!loaded.ok()) {
    for (const gc2cl::Diagnostic& d : loaded.errors) {
      std::fprintf(stderr, "%s\n", gc2cl::format_diagnostic(d).c_str());
    }
    std::fprintf(stderr, "fuzz_rule_apply: the fixed ruleset does not load\n");
    std::abort();
  }
  g_ruleset = std::move(loaded.ruleset);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto source = std::make_shared<const gc2cl::SourceText>(
      "fuzz.cu", std::string(reinterpret_cast<const char*>(data), size));
  const gc2cl::RuleEngine engine(*g_ruleset);

  // As a header: the whole file is one host document.
  apply_and_check(engine, gc2cl::Document::from_source("fuzz.h", source), gc2cl::Scope::Host);

  // As a CUDA translation unit: the translator's split, then both documents. A target with small
  // limits, so argument packing runs too.
  const gc2cl::Structure structure = gc2cl::scan_structure(*source);
  gc2cl::SplitOptions options;
  options.relative_path = "fuzz.cu";
  options.cl_file = "fuzz.cl";
  options.target.name = "fuzz-target";
  options.target.packing = gc2cl::PackingPolicy::OverLimit;
  options.target.max_kernel_args = 4;
  options.target.max_parameter_size = 64;
  options.target.fp64 = false;
  const gc2cl::SplitResult split = gc2cl::split_cuda_tu(*source, structure, options);
  check_diagnostics(split.diagnostics);
  for (const gc2cl::KernelRecord& k : split.kernels) {
    FUZZ_CHECK(k.status == "translated" || k.status == "unsupported", "kernel status");
    FUZZ_CHECK(k.param_count >= 0 && k.param_bytes >= 0, "kernel argument counts");
  }
  for (const gc2cl::Piece& p : split.host) {
    if (p.kind == gc2cl::Piece::Kind::Copy) {
      FUZZ_CHECK(p.source.begin <= p.source.end && p.source.end <= size, "host copy piece in range");
    }
  }
  for (const gc2cl::Piece& p : split.device) {
    if (p.kind == gc2cl::Piece::Kind::Copy) {
      FUZZ_CHECK(p.source.begin <= p.source.end && p.source.end <= size,
                 "device copy piece in range");
    }
  }
  apply_and_check(engine, gc2cl::Document::from_pieces("fuzz.cpp", source, split.host),
                  gc2cl::Scope::Host);
  if (!split.device.empty()) {
    apply_and_check(engine, gc2cl::Document::from_pieces("fuzz.cl", source, split.device),
                    gc2cl::Scope::Device);
  }
  return 0;
}
