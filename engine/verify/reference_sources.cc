#include "verify/reference_sources.h"

#include <filesystem>
#include <memory>

#include <re2/re2.h>

#include "file_bytes.h"
#include "pipeline/build_check.h"
#include "pipeline/inventory.h"
#include "pipeline/mathworks_runtime.h"
#include "pipeline/translate.h"
#include "rules/apply.h"
#include "rules/document.h"
#include "source_text.h"

namespace fs = std::filesystem;

namespace gc2cl {

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

bool left_out_of_build(const std::string& relative_path, const std::string& text) {
  const std::string stem = fs::path(relative_path).stem().string();
  if (stem.find("mexapi_version") != std::string::npos || ends_with(stem, "_mex") ||
      ends_with(stem, "_api")) {
    return true;
  }
  return text.find("mexFunction(") != std::string::npos || text.find("int main(") != std::string::npos ||
         text.find("int32_T main(") != std::string::npos;
}

std::string reference_ruleset_dir() {
  return (fs::path(builtin_ruleset_dir()) / ".." / "cuda-cpu-reference").lexically_normal().string();
}

std::string reference_include_dir() {
  return (fs::path(helper_runtime_dir("include")) / ".." / "reference").lexically_normal().string();
}

ReferenceSources make_reference_sources(const std::string& export_dir, const Ruleset& ruleset) {
  ReferenceSources out;
  const Inventory inv = take_inventory(export_dir);
  if (!inv.ok) {
    out.failed = true;
    out.diagnostics = inv.errors;
    return out;
  }
  const RuleEngine engine(ruleset);
  RuleHits hits;
  const std::string helper_include = helper_runtime_dir("include");
  bool uses_fft = false, uses_solver = false;
  for (const InventoryEntry& e : inv.files) {
    const bool top_level = e.relative_path.rfind("examples/", 0) != 0;
    std::string bytes;
    if (e.kind == FileKind::Symlink || e.kind == FileKind::PtxBlob || e.kind == FileKind::ExampleMain) {
      continue;
    }
    if (!read_file((fs::path(export_dir) / e.relative_path).string(), &bytes)) {
      out.failed = true;
      out.diagnostics.push_back({"GC2CL-E020", Severity::Error, e.relative_path, 0, 0, "verify",
                                 "cannot read the file", ""});
      return out;
    }
    if (e.kind == FileKind::MathWorksRuntime) {
      const RuntimeFile rt = classify_runtime_file(e.relative_path, helper_include);
      if (rt.replaced) continue;
      if (!ends_with(e.relative_path, ".h") && !ends_with(e.relative_path, ".hpp")) {
        out.unsupported = "the export uses the MathWorks " + rt.family + " (" + e.relative_path +
                          "), which the reference does not emulate";
      }
      out.files.push_back({e.relative_path, std::move(bytes)});
      continue;
    }
    if (e.kind == FileKind::CudaTu) {
      // cuFFT and cuSOLVER run on FFTW and LAPACKE in the reference (helper_runtime/reference's
      // cufft.h, cusolverDn.h); cuBLAS is plain loops and links nothing.
      static const RE2 fft("\\bcufft[A-Z]\\w*\\s*\\(|\\bacquireCUFFTPlan\\s*\\(");
      static const RE2 solver("\\bcusolver[A-Z]\\w*\\s*\\(");
      if (RE2::PartialMatch(bytes, fft)) uses_fft = true;
      if (RE2::PartialMatch(bytes, solver)) uses_solver = true;
      auto source = std::make_shared<const SourceText>(e.relative_path, std::move(bytes));
      const std::string cpp = e.relative_path.substr(0, e.relative_path.size() - 3) + ".cpp";
      ApplyOutcome done = engine.apply(Document::from_source(cpp, source), Scope::Host, &hits);
      out.diagnostics.insert(out.diagnostics.end(), done.diagnostics.begin(), done.diagnostics.end());
      if (done.failed) {
        out.failed = true;
        return out;
      }
      if (top_level && !left_out_of_build(e.relative_path, source->bytes())) out.compile.push_back(cpp);
      out.files.push_back({cpp, std::move(done.document).take_text()});
      continue;
    }
    const bool c_source = ends_with(e.relative_path, ".cpp") || ends_with(e.relative_path, ".c");
    if (c_source && top_level && !left_out_of_build(e.relative_path, bytes)) {
      out.compile.push_back(e.relative_path);
    }
    out.files.push_back({e.relative_path, std::move(bytes)});
  }
  if (uses_fft) out.libraries.push_back("-lfftw3 -lfftw3f");
  if (uses_solver) out.libraries.push_back("-llapacke");
  return out;
}

}  // namespace gc2cl
