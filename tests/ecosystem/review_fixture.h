// A small translation written out as an export folder, an out-dir and a gc2cl-report.json in the
// report's shape, with provenance spans computed from the texts, so the review library is tested
// through load_review_input() exactly as on a real out-dir.
#pragma once
#include <string>
#include <vector>

#include "review/review_input.h"

namespace gc2cl::testing {

// Writes ROOT/export/{mini.cu,mini.h} and ROOT/out/{mini.cpp,mini.cl,mini.h,gc2cl-report.json}.
// Returns false if a file cannot be written.
bool write_review_fixture(const std::string& root);

// What describe_ruleset() would give for the fixture's rules (the report holds only hit counts).
std::vector<RuleInfo> fixture_rule_descriptions();

}  // namespace gc2cl::testing
