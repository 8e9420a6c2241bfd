// Fuzz target: rule loading. The input is the text of one rule file, written into a temporary
// ruleset (a fixed ruleset.yaml + rules/fuzz.yaml) and loaded through load_ruleset, both phases,
// exactly as `gc2cl translate --ruleset` would. The same text is also parsed as a ruleset.yaml
// (read_ruleset_file + compile_ruleset). Besides "no crash, no sanitizer report": loading either
// succeeds with no errors or fails with errors that all carry a code, a file and a line inside the
// input; and a loaded rule's pattern can be run over its own examples. The same bytes are also
// loaded as a target profile (load_target_profile), the other YAML data gc2cl reads.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_check.h"
#include "rules/rule_yaml.h"
#include "rules/ruleset.h"
#include "target_profile.h"

namespace {

namespace fs = std::filesystem;

std::string g_dir;        // the temporary ruleset folder
std::string g_rule_file;  // g_dir/rules/fuzz.yaml
std::string g_target_file;  // g_dir/fuzz-target.yaml

int line_count(const std::string& text) {
  int lines = 1;
  for (char c : text) lines += c == '\n';
  return lines;
}

void check_errors(const std::vector<gc2cl::Diagnostic>& errors, const std::string& file,
                  int lines) {
  for (const gc2cl::Diagnostic& d : errors) {
    FUZZ_CHECK(!d.code.empty(), "an error has a code");
    FUZZ_CHECK(d.severity == gc2cl::Severity::Error, "loading problems are errors");
    FUZZ_CHECK(!d.message.empty(), "an error has a message");
    FUZZ_CHECK(!gc2cl::format_diagnostic(d).empty(), "an error formats");
    if (d.file == file) {
      // yaml-cpp may point one line past the end at an unexpected end of input.
      FUZZ_CHECK(d.line >= 0 && d.line <= lines + 1, "an error's line lies in the input");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char tmpl[] = "/tmp/gc2cl-fuzz-rule-load.XXXXXX";
  const char* dir = mkdtemp(tmpl);
  if (!dir) std::abort();
  g_dir = dir;
  fs::create_directories(g_dir + "/rules");
  std::ofstream(g_dir + "/ruleset.yaml")
      << "name: fuzz\nphases: [includes, qualifiers, builtins, host-api, report]\n"
         "rule_dirs: [rules]\n";
  g_rule_file = g_dir + "/rules/fuzz.yaml";
  g_target_file = g_dir + "/fuzz-target.yaml";
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(g_dir, ec);
  });

  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const int lines = line_count(text);
  {
    std::ofstream out(g_rule_file, std::ios::binary | std::ios::trunc);
    out << text;
  }

  gc2cl::RulesetLoadResult loaded = gc2cl::load_ruleset(g_dir, {});
  FUZZ_CHECK(loaded.ok() == loaded.errors.empty(), "ok() exactly when there are no errors");
  FUZZ_CHECK(loaded.errors.empty() == (loaded.ruleset != nullptr),
             "a ruleset is returned exactly when there are no errors");
  check_errors(loaded.errors, g_rule_file, lines);
  if (loaded.ok()) {
    for (const gc2cl::CompiledRule& rule : loaded.ruleset->rules) {
      FUZZ_CHECK(rule.pattern != nullptr, "a compiled rule has a pattern");
      FUZZ_CHECK(rule.phase_index >= 0 &&
                     rule.phase_index < static_cast<int>(loaded.ruleset->phases.size()),
                 "phase index in range");
      for (const gc2cl::ExampleSpec& ex : rule.spec.examples) {
        gc2cl::MatchSubject subject{ex.input, nullptr};
        gc2cl::PatternMatch match;
        std::size_t from = 0;
        for (int n = 0; n < 64 && from <= ex.input.size(); ++n) {
          if (!rule.pattern->find(subject, from, &match)) break;
          FUZZ_CHECK(match.span.begin >= from && match.span.end <= ex.input.size() &&
                         match.span.begin <= match.span.end,
                     "a match lies in the subject, after `from`");
          for (const gc2cl::HoleValue& h : match.holes) {
            FUZZ_CHECK(h.span.begin <= h.span.end && h.span.end <= ex.input.size(),
                       "a hole lies in the subject");
          }
          from = match.span.end > match.span.begin ? match.span.end : match.span.begin + 1;
        }
      }
    }
  }

  // The same bytes as a ruleset.yaml, in memory.
  gc2cl::RulesetSpec spec;
  std::vector<gc2cl::Diagnostic> errors;
  gc2cl::read_ruleset_file("fuzz/ruleset.yaml", text, &spec, &errors);
  check_errors(errors, "fuzz/ruleset.yaml", lines);
  if (errors.empty()) {
    gc2cl::RulesetLoadResult compiled = gc2cl::compile_ruleset(std::move(spec));
    check_errors(compiled.errors, "fuzz/ruleset.yaml", lines);
  }

  // The same bytes as a target profile.
  {
    std::ofstream out(g_target_file, std::ios::binary | std::ios::trunc);
    out << text;
  }
  gc2cl::TargetLoadResult target = gc2cl::load_target_profile(g_target_file);
  FUZZ_CHECK(target.ok == target.errors.empty(), "a profile loads exactly when there are no errors");
  check_errors(target.errors, g_target_file, lines);
  if (target.ok) {
    FUZZ_CHECK(target.profile.max_kernel_args >= 0 && target.profile.max_parameter_size >= 0 &&
                   target.profile.max_work_group_size >= 0,
               "a loaded profile has no negative limits");
  }

  return 0;
}
