// Golden-case driver: translates tests/golden/<case>/input/ the way the pipeline does (structure
// scan, then pipeline/translate_unit.h: the split, both documents' phases, leftover scans, kernel
// downgrade and the stubbed launches of cut kernels) and compares the result with
// <case>/expected/ byte for byte, or (`write`) replaces expected/.
//   golden_driver check|write CASE_DIR RULESET_DIR TARGETS_DIR
// CASE_DIR/target (optional, one line) names the target profile; default pocl-cpu.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "cuda_split.h"
#include "pipeline/build_check.h"
#include "pipeline/mathworks_runtime.h"
#include "rules/apply.h"
#include "rules/document.h"
#include "rules/ruleset.h"
#include "structure.h"
#include "target_profile.h"
#include "pipeline/translate_unit.h"
#include "translate/external_helpers.h"

namespace fs = std::filesystem;
using namespace gc2cl;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

std::string kernel_line(const KernelRecord& k) {
  std::ostringstream o;
  o << k.name << " (" << k.cuda_name << ", " << k.file << ":" << k.line << "): " << k.status
    << (k.reason.empty() ? "" : " - " + k.reason) << "; args " << k.param_count << " ("
    << k.param_bytes << " bytes, " << k.original_param_count << " in CUDA)"
    << (k.packed ? ", packed" : "") << (k.exceeds_target_limits ? ", EXCEEDS TARGET LIMITS" : "")
    << "\n";
  return o.str();
}

// Output files of one case, by relative path.
bool translate_case(const fs::path& case_dir, const Ruleset& ruleset, const TargetProfile& target,
                    std::map<std::string, std::string>* out) {
  const fs::path input = case_dir / "input";
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(input))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  // MathWorks runtime files that helper_runtime replaces are not emitted, as in translate.
  const std::string helper_include = helper_runtime_dir("include");
  files.erase(std::remove_if(files.begin(), files.end(),
                             [&](const fs::path& f) {
                               return classify_runtime_file(fs::relative(f, input).generic_string(),
                                                            helper_include).replaced;
                             }),
              files.end());
  std::vector<std::shared_ptr<SourceText>> headers;
  for (const fs::path& f : files) {
    const std::string ext = f.extension().string();
    if (ext == ".h" || ext == ".hpp" || ext == ".cuh")
      headers.push_back(std::make_shared<SourceText>(fs::relative(f, input).generic_string(),
                                                     read_file(f)));
  }
  // __device__ helpers one TU defines for others, as translate finds them.
  std::vector<std::pair<std::string, std::shared_ptr<const SourceText>>> cuda_tus;
  for (const fs::path& f : files)
    if (f.extension() == ".cu")
      cuda_tus.emplace_back(fs::relative(f, input).generic_string(),
                            std::make_shared<SourceText>(fs::relative(f, input).generic_string(),
                                                         read_file(f)));
  const ExternalHelpers external =
      cuda_tus.size() > 1 ? find_external_helpers(cuda_tus) : ExternalHelpers{};
  RuleEngine engine(ruleset);
  RuleHits hits;
  std::string diagnostics_text;
  std::string kernels_text;
  for (const fs::path& f : files) {
    const std::string rel = fs::relative(f, input).generic_string();
    const std::string ext = f.extension().string();
    std::vector<Diagnostic> diags;
    if (ext == ".cu") {
      std::shared_ptr<const SourceText> src = std::make_shared<SourceText>(rel, read_file(f));
      const Structure st = scan_structure(*src);
      const std::string stem = rel.substr(0, rel.size() - 3);
      SplitOptions opt;
      opt.relative_path = rel;
      opt.cl_file = fs::path(stem + ".cl").filename().string();
      opt.target = target;
      opt.external = &external;
      for (const auto& h : headers) opt.headers.push_back(HeaderSource{h->path(), h.get()});
      const UnitResult unit = translate_unit(src, st, opt, stem + ".cpp", stem + ".cl", engine, &hits);
      diags = unit.diagnostics;
      (*out)[stem + ".cpp"] = unit.host.text();
      if (unit.has_device) (*out)[stem + ".cl"] = unit.device.text();
      for (const KernelRecord& k : unit.kernels) kernels_text += kernel_line(k);
    } else if (ext == ".h" || ext == ".hpp" || ext == ".cuh") {
      auto src = std::make_shared<SourceText>(rel, read_file(f));
      ApplyOutcome host = engine.apply(Document::from_source(rel, src), Scope::Host, &hits);
      diags = host.diagnostics;
      (*out)[rel] = host.document.text();
    } else {
      (*out)[rel] = read_file(f);
    }
    std::stable_sort(diags.begin(), diags.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return a.file != b.file ? a.file < b.file : a.line != b.line ? a.line < b.line : a.col < b.col;
    });
    for (const Diagnostic& d : diags) diagnostics_text += format_diagnostic(d) + "\n";
  }
  (*out)["diagnostics.txt"] = diagnostics_text;
  (*out)["kernels.txt"] = kernels_text;
  return true;
}

int first_difference_line(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  return 1 + static_cast<int>(std::count(a.begin(), a.begin() + static_cast<long>(i), '\n'));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: golden_driver check|write CASE_DIR RULESET_DIR TARGETS_DIR\n";
    return 1;
  }
  const std::string mode = argv[1];
  const fs::path case_dir = argv[2];
  RulesetLoadResult rs = load_ruleset(argv[3], {});
  if (!rs.ok()) {
    for (const Diagnostic& d : rs.errors) std::cerr << format_diagnostic(d) << "\n";
    return 2;
  }
  std::string target_name = "pocl-cpu";
  if (fs::exists(case_dir / "target")) target_name = trim(read_file(case_dir / "target"));
  TargetLoadResult target = load_target_profile((fs::path(argv[4]) / (target_name + ".yaml")).string());
  if (!target.ok) {
    for (const Diagnostic& d : target.errors) std::cerr << format_diagnostic(d) << "\n";
    return 2;
  }
  std::map<std::string, std::string> out;
  translate_case(case_dir, *rs.ruleset, target.profile, &out);
  const fs::path expected = case_dir / "expected";
  if (mode == "write") {
    fs::remove_all(expected);
    for (const auto& [rel, bytes] : out) {
      fs::create_directories((expected / rel).parent_path());
      std::ofstream(expected / rel, std::ios::binary) << bytes;
    }
    std::cout << "wrote " << out.size() << " files to " << expected.string() << "\n";
    return 0;
  }
  int failures = 0;
  for (const auto& [rel, bytes] : out) {
    if (!fs::exists(expected / rel)) {
      std::cout << case_dir.filename().string() << ": missing expected/" << rel << "\n";
      ++failures;
      continue;
    }
    const std::string want = read_file(expected / rel);
    if (want != bytes) {
      std::cout << case_dir.filename().string() << ": expected/" << rel << " differs from line "
                << first_difference_line(want, bytes) << "\n--- got ---\n" << bytes << "\n";
      ++failures;
    }
  }
  if (fs::exists(expected))
    for (const auto& e : fs::recursive_directory_iterator(expected))
      if (e.is_regular_file() &&
          out.count(fs::relative(e.path(), expected).generic_string()) == 0) {
        std::cout << case_dir.filename().string() << ": unexpected file expected/"
                  << fs::relative(e.path(), expected).generic_string() << "\n";
        ++failures;
      }
  if (failures == 0) std::cout << case_dir.filename().string() << ": ok\n";
  return failures == 0 ? 0 : 1;
}
