// The gc2cl commands: translate, scan and rules, as library calls returning exit codes.
#include "pipeline/translate.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "file_bytes.h"
#include "pipeline/build_check.h"
#include "pipeline/mathworks_runtime.h"
#include "translate/external_helpers.h"
#include "pipeline/inventory.h"
#include "pipeline/out_dir.h"
#include "pipeline/report_json.h"
#include "pipeline/ruleset_cache.h"
#include "pipeline/target_cache.h"
#include "pipeline/translate_unit.h"
#include "pipeline/progress_line.h"
#include "pipeline/translate_verification.h"
#include "translate/kernel_inventory.h"
#include "pipeline/unified_diff.h"
#include "pipeline/verify_outputs.h"
#include "rules/apply.h"
#include "rules/error_codes.h"
#include "rules/examples.h"
#include "structure.h"
#include "target_profile.h"
#include "translate/code_search.h"
#include "translate/kernel_status.h"

#ifndef GC2CL_VERSION
#define GC2CL_VERSION "0.0.0"
#endif
#ifndef GC2CL_SOURCE_ROOT
#define GC2CL_SOURCE_ROOT "."
#endif

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

Diagnostic error_diag(const char* code, std::string file, std::string message,
                      std::string hint = {}) {
  Diagnostic d;
  d.code = code;
  d.severity = Severity::Error;
  d.file = std::move(file);
  d.message = std::move(message);
  d.hint = std::move(hint);
  return d;
}

std::string replace_suffix(const std::string& path, const std::string& from, const std::string& to) {
  return path.substr(0, path.size() - from.size()) + to;
}

void sort_diagnostics(std::vector<Diagnostic>* diags) {
  std::stable_sort(diags->begin(), diags->end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.file != b.file) return a.file < b.file;
    if (a.line != b.line) return a.line < b.line;
    return a.col < b.col;
  });
}

bool is_build_failure(const Diagnostic& d) {
  return d.code == codes::k_cl_build_failed || d.code == codes::k_cpp_compile_failed;
}

bool counts_as_untranslated(const Diagnostic& d) {
  return means_untranslated(d) || d.code == codes::k_ptx_blob || is_build_failure(d);
}


// `int main(` in code (not in a comment or string).
bool defines_main(const SourceText& src) {
  const std::string& code = src.code_view();
  for (std::size_t at = code.find("main"); at != std::string::npos; at = code.find("main", at + 4)) {
    if (at > 0 && is_ident_char(code[at - 1])) continue;
    const std::size_t p = skip_space(code, at + 4);
    if (p >= code.size() || code[p] != '(') continue;
    std::size_t b = at;
    while (b > 0 && (code[b - 1] == ' ' || code[b - 1] == '\t' || code[b - 1] == '\n')) --b;
    if (b >= 3 && code.compare(b - 3, 3, "int") == 0) return true;
  }
  return false;
}

// "a.cu, b.hpp and 3 more": file lists in one-line diagnostics.
std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(names.size(), 4);
  for (std::size_t i = 0; i < shown; ++i) out += (i == 0 ? "" : ", ") + names[i];
  if (names.size() > shown) out += " and " + std::to_string(names.size() - shown) + " more";
  return out;
}


struct Loaded {
  std::unique_ptr<Ruleset> ruleset;
  TargetProfile target;
  std::vector<Diagnostic> errors;
};

Loaded load_rules(const RulesetChoice& choice) {
  Loaded loaded;
  const std::string dir = choice.ruleset_dir.empty() ? builtin_ruleset_dir() : choice.ruleset_dir;
  RulesetLoadResult r = load_ruleset_cached(dir, choice.extra_rules, choice.ruleset_dir.empty());
  loaded.errors = std::move(r.errors);
  if (loaded.errors.empty()) loaded.ruleset = std::move(r.ruleset);
  return loaded;
}

void load_target(const std::string& target, Loaded* loaded) {
  std::string name = target.empty() ? loaded->ruleset->default_target : target;
  if (name.empty()) name = "pocl-cpu";
  std::string path;
  const bool is_file = name.find('/') != std::string::npos ||
                       (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0);
  path = is_file ? name
                 : (fs::path(loaded->ruleset->dir) / ".." / "targets" / (name + ".yaml"))
                       .lexically_normal()
                       .string();
  std::error_code ec;
  if (!is_file && !fs::is_regular_file(path, ec)) {
    // A custom ruleset without its own targets/ uses the built-in profiles.
    const std::string builtin =
        (fs::path(builtin_ruleset_dir()) / ".." / "targets" / (name + ".yaml")).lexically_normal().string();
    if (fs::is_regular_file(builtin, ec)) path = builtin;
  }
  if (!fs::is_regular_file(path, ec)) {
    loaded->errors.push_back(error_diag(codes::k_target, path,
                                        "target profile '" + name + "' not found",
                                        "--target takes a NAME from rulesets/targets or a FILE"));
    return;
  }
  TargetLoadResult t = load_target_profile_cached(path);
  if (!t.ok) {
    loaded->errors.insert(loaded->errors.end(), t.errors.begin(), t.errors.end());
    return;
  }
  loaded->target = t.profile;
}

std::string export_name_of(const std::string& export_dir) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(export_dir, ec), ec);
  std::string name = p.filename().string();
  if (name.empty()) name = p.parent_path().filename().string();
  return name;
}

// --verbose: one line per file, then which rules fired.
std::string verbose_lines(const Translation& t) {
  std::ostringstream o;
  for (const auto& [source, outputs] : t.file_outputs) {
    o << "gc2cl: " << source << " ->";
    if (outputs.empty()) o << " (nothing)";
    for (const std::string& out : outputs) o << " " << out;
    o << "\n";
  }
  int fired = 0;
  std::vector<std::pair<int, std::string>> by_hits;
  for (const auto& [id, n] : t.rule_hits) {
    if (n > 0) {
      ++fired;
      by_hits.emplace_back(-n, id);
    }
  }
  std::sort(by_hits.begin(), by_hits.end());
  o << "gc2cl: rules: " << fired << " of " << t.rule_hits.size() << " fired\n";
  for (const auto& [minus_n, id] : by_hits) o << "gc2cl:   " << -minus_n << "\t" << id << "\n";
  return o.str();
}

std::string summary_line(const Translation& t, const std::string& verb) {
  int errors = 0, warnings = 0, unsupported = 0;
  for (const Diagnostic& d : t.diagnostics) {
    if (d.severity == Severity::Error) ++errors;
    if (d.severity == Severity::Warning) ++warnings;
  }
  std::size_t unverified = 0;
  for (const KernelRecord& k : t.kernels) {
    if (k.status == "unverified") ++unverified;
    else if (k.status != "translated") ++unsupported;
  }
  std::ostringstream o;
  o << "gc2cl: " << verb << " " << t.translation_units << " translation unit"
    << (t.translation_units == 1 ? "" : "s") << ", " << t.kernels.size() << " kernel"
    << (t.kernels.size() == 1 ? "" : "s") << " (" << (t.kernels.size() - unsupported - unverified)
    << " translated, ";
  if (unverified > 0) o << unverified << " unverified (" << t.unverified_reason << "), ";
  o << unsupported << " unsupported); " << errors << " error"
    << (errors == 1 ? "" : "s") << ", " << warnings << " warning" << (warnings == 1 ? "" : "s");
  return o.str();
}

}  // namespace

std::string gc2cl_version() { return GC2CL_VERSION; }

std::string builtin_ruleset_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path() / ".." / "share" / "gc2cl" / "rulesets" / "gpucoder";
    if (fs::exists(installed / "ruleset.yaml", ec)) return installed.lexically_normal().string();
  }
  return std::string(GC2CL_SOURCE_ROOT) + "/rulesets/gpucoder";
}

namespace {

// One CUDA TU translated (by a worker thread when --jobs > 1), waiting to be emitted in order.
struct TuWork {
  const InventoryEntry* entry = nullptr;
  bool failed = false;
  std::vector<Diagnostic> diagnostics;
  RuleHits hits;
  std::shared_ptr<const SourceText> src;
  std::string cpp, cl;
  Document host;
  bool has_device = false;
  Document device;
  std::vector<KernelRecord> kernels;
  std::unique_ptr<LineMap> host_map;  // --check
};

bool load_source(const fs::path& root, const InventoryEntry& e, std::vector<Diagnostic>* diags,
                 std::shared_ptr<const SourceText>* out) {
  std::string bytes;
  if (!read_file((root / e.relative_path).string(), &bytes)) {
    diags->push_back(error_diag(codes::k_input, e.relative_path, "cannot read file"));
    return false;
  }
  if ((e.kind == FileKind::CudaTu || e.kind == FileKind::ExampleMain ||
       e.kind == FileKind::Header) &&
      bytes.find('\0') != std::string::npos) {
    diags->push_back(error_diag(codes::k_input, e.relative_path,
                                "binary file (NUL bytes) where CUDA source was expected",
                                "remove it from the export or rename it"));
    return false;
  }
  *out = std::make_shared<const SourceText>(e.relative_path, std::move(bytes));
  return true;
}

void note_unterminated(const SourceText& src, std::vector<Diagnostic>* diags) {
  if (!src.has_unterminated_literal()) return;
  Diagnostic d;
  d.code = codes::k_unterminated;
  d.severity = Severity::Warning;
  d.file = src.path();
  const LineCol lc = src.line_col(src.unterminated_offset());
  d.line = lc.line;
  d.col = lc.col;
  d.message = "unterminated comment or literal: the rest of the file is not seen as code";
  diags->push_back(std::move(d));
}

void translate_tu(const fs::path& root, const RuleEngine& engine, const TargetProfile& target,
                  const std::vector<HeaderSource>& headers, const ExternalHelpers* external,
                  const BuildCheck* check, TuWork* w) {
  const InventoryEntry& e = *w->entry;
  engine.register_rules(&w->hits);
  if (!load_source(root, e, &w->diagnostics, &w->src)) {
    w->failed = true;
    return;
  }
  const SourceText& src = *w->src;
  const Structure structure = scan_structure(src);
  w->diagnostics.insert(w->diagnostics.end(), structure.problems.begin(), structure.problems.end());
  // A TU whose brackets, literals or launches do not close is not GPU Coder output (nvcc would
  // reject it too): refuse it with the scanner's located errors rather than emit code built on a
  // guessed structure.
  for (const Diagnostic& d : structure.problems) {
    if (d.severity == Severity::Error) {
      w->failed = true;
      return;
    }
  }
  note_unterminated(src, &w->diagnostics);
  w->cpp = replace_suffix(e.relative_path, ".cu", ".cpp");
  w->cl = replace_suffix(e.relative_path, ".cu", ".cl");
  SplitOptions options;
  options.relative_path = e.relative_path;
  options.cl_file = fs::path(w->cl).filename().string();
  options.target = target;
  options.headers = headers;
  options.external = external;
  DeviceCheck device_check;
  if (check && check->build_cl) {
    device_check = [check, w](Document* device, std::vector<KernelRecord>* kernels,
                              std::vector<Diagnostic>* diags) {
      check_device_build(*check, w->cl, device, kernels, diags);
    };
  }
  UnitResult unit = translate_unit(w->src, structure, options, w->cpp, w->cl, engine, &w->hits, device_check);
  w->failed = w->failed || unit.failed;
  w->diagnostics.insert(w->diagnostics.end(), unit.diagnostics.begin(), unit.diagnostics.end());
  if (check && check->compile_cpp) w->host_map = std::make_unique<LineMap>(unit.host);
  w->host = std::move(unit.host);
  w->device = std::move(unit.device);
  w->has_device = unit.has_device;
  w->kernels = std::move(unit.kernels);
}

}  // namespace

Translation translate_export(const std::string& export_dir, const Ruleset& ruleset,
                             const TargetProfile& target, bool with_diff, const OutputSink& sink,
                             const RunControl& control) {
  VerificationClock clock;
  const BuildCheck timed_check =
      control.check != nullptr ? clock.timed(*control.check) : BuildCheck{};
  const BuildCheck* check = control.check != nullptr ? &timed_check : nullptr;
  Translation t;
  Inventory inv = take_inventory(export_dir);
  t.diagnostics = inv.diagnostics;
  if (check) t.diagnostics.insert(t.diagnostics.end(), check->notes.begin(), check->notes.end());
  std::vector<std::pair<std::string, LineMap>> host_maps;  // --check: emitted .cpp -> .cu lines
  const fs::path root(export_dir);
  // Outputs go to the sink as they are made (nothing but headers is held), or into t.files.
  std::size_t emitted = 0;
  auto put = [&](OutputFile f) {
    ++emitted;
    if (t.write_failed) return;
    if (sink) {
      if (!sink(f)) t.write_failed = true;
    } else {
      t.files.push_back(std::move(f));
    }
  };
  auto load = [&](const InventoryEntry& e) -> std::shared_ptr<const SourceText> {
    std::shared_ptr<const SourceText> src;
    if (!load_source(root, e, &t.diagnostics, &src)) t.failed = true;
    return src;
  };
  // Headers first: the split inlines the struct types kernels use.
  std::map<std::string, std::shared_ptr<const SourceText>> header_sources;
  std::vector<HeaderSource> headers;
  for (const InventoryEntry& e : inv.files) {
    if (e.kind != FileKind::Header) continue;
    if (auto src = load(e)) {
      headers.push_back(HeaderSource{e.relative_path, src.get()});
      header_sources.emplace(e.relative_path, std::move(src));
    }
  }
  // __device__ helpers a TU defines for others (relocatable device code), found before any TU
  // is translated so that each .cl can carry the ones it calls.
  ExternalHelpers external;
  {
    std::vector<std::pair<std::string, std::shared_ptr<const SourceText>>> cuda_tus;
    const auto tu_count = std::count_if(inv.files.begin(), inv.files.end(), [](const InventoryEntry& e) {
      return e.kind == FileKind::CudaTu;
    });
    for (const InventoryEntry& e : inv.files) {
      if (e.kind != FileKind::CudaTu || tu_count < 2) continue;
      std::vector<Diagnostic> ignored;  // reported when the TU itself is translated
      std::shared_ptr<const SourceText> src;
      if (load_source(root, e, &ignored, &src)) cuda_tus.emplace_back(e.relative_path, std::move(src));
    }
    if (cuda_tus.size() > 1) external = find_external_helpers(cuda_tus);
  }
  RuleEngine engine(ruleset);
  RuleHits hits;
  engine.register_rules(&hits);
  std::vector<FileRecord> records;
  std::vector<EmittedDocument> docs;
  std::vector<TranslatedTu> tus;
  std::vector<std::string> other_sources;
  auto emit = [&](const std::string& source_rel, Document doc) {
    docs.push_back(EmittedDocument{doc.name(), source_rel, provenance_of(doc)});
    if (with_diff) {
      t.diff += unified_diff(doc.original().bytes(), doc.text(), "a/" + source_rel,
                             "b/" + doc.name());
    }
    std::string name = doc.name();
    put(OutputFile{std::move(name), std::move(doc).take_text()});
  };
  // CUDA TUs are translated ahead in windows of `window` entries (in parallel with --jobs) and
  // emitted strictly in inventory order, so every output is the same for every job count.
  const int jobs = std::max(1, control.jobs);
  const std::size_t window = jobs == 1 ? 1 : static_cast<std::size_t>(4 * jobs);
  std::vector<std::unique_ptr<TuWork>> work(inv.files.size());
  std::size_t prepared = 0;  // entries [0, prepared) have their TU work done
  auto prepare_from = [&](std::size_t first) {
    std::vector<TuWork*> batch;
    std::size_t i = first;
    for (; i < inv.files.size() && batch.size() < window; ++i) {
      const InventoryEntry& e = inv.files[i];
      if (e.kind != FileKind::CudaTu && e.kind != FileKind::ExampleMain) continue;
      work[i] = std::make_unique<TuWork>();
      work[i]->entry = &e;
      batch.push_back(work[i].get());
    }
    prepared = i;
    if (batch.size() <= 1 || jobs == 1) {
      for (TuWork* w : batch) translate_tu(root, engine, target, headers, &external, check, w);
      return;
    }
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
      for (std::size_t k = next++; k < batch.size(); k = next++) {
        translate_tu(root, engine, target, headers, &external, check, batch[k]);
      }
    };
    std::vector<std::thread> threads;
    const std::size_t n = std::min(batch.size(), static_cast<std::size_t>(jobs));
    for (std::size_t k = 1; k < n; ++k) threads.emplace_back(worker);
    worker();
    for (std::thread& th : threads) th.join();
  };
  const std::string helper_include = helper_runtime_dir("include");
  std::map<std::string, std::vector<std::string>> runtime_replaced, runtime_unsupported;
  // Verification builds for the progress line: one .cl and one .cpp per TU at most.
  const bool builds_cl = check && check->build_cl, builds_cpp = check && check->compile_cpp;
  const int per_tu = (builds_cl ? 1 : 0) + (builds_cpp ? 1 : 0);
  std::atomic<int> builds_done{0}, builds_total{0};
  if (control.build_progress) {
    for (const InventoryEntry& e : inv.files)
      if (e.kind == FileKind::CudaTu || e.kind == FileKind::ExampleMain) builds_total += per_tu;
  }
  auto built = [&](int done, int dropped) {
    if (!control.build_progress || builds_total == 0) return;
    const int now = builds_done += done;
    control.build_progress(now, builds_total -= dropped);
  };
  // Kernels in files that are not translated are still accounted for in the report.
  auto runtime_label = [](const std::string& family) {
    return family.rfind("MathWorks", 0) == 0 ? family : "MathWorks " + family;
  };
  auto account_kernels = [&](const SourceText& text, const std::string& rel, const std::string& why) {
    for (KernelRecord& k : kernels_not_translated(text, rel, why)) t.kernels.push_back(std::move(k));
  };
  std::size_t index = 0;
  for (const InventoryEntry& e : inv.files) {
    const std::size_t i = index++;
    if (t.failed || t.write_failed) break;
    if (control.progress) control.progress(i, inv.files.size());
    FileRecord rec{e.relative_path, e.kind, {}};
    if (e.kind == FileKind::CudaTu || e.kind == FileKind::ExampleMain) {
      if (i >= prepared) prepare_from(i);
      std::unique_ptr<TuWork> w = std::move(work[i]);
      t.diagnostics.insert(t.diagnostics.end(), w->diagnostics.begin(), w->diagnostics.end());
      for (const auto& [id, n] : w->hits) hits[id] += n;
      if (!w->src) {  // unreadable
        built(0, per_tu);
        t.failed = true;
        records.push_back(std::move(rec));
        continue;
      }
      ++t.translation_units;
      t.failed = t.failed || w->failed;
      if (w->host_map) host_maps.emplace_back(w->cpp, std::move(*w->host_map));
      emit(e.relative_path, std::move(w->host));
      rec.outputs.push_back(w->cpp);
      TranslatedTu tu{e.relative_path, w->cpp, "", e.kind == FileKind::ExampleMain};
      if (builds_cl) built(w->has_device ? 1 : 0, w->has_device ? 0 : 1);
      if (w->has_device) {
        emit(e.relative_path, std::move(w->device));
        rec.outputs.push_back(w->cl);
        tu.cl_path = w->cl;
      }
      t.kernels.insert(t.kernels.end(), w->kernels.begin(), w->kernels.end());
      tus.push_back(tu);
      records.push_back(std::move(rec));
      continue;
    }
    if (e.kind == FileKind::MathWorksRuntime) {
      const RuntimeFile rf = classify_runtime_file(e.relative_path, helper_include);
      if (rf.replaced) {  // helper_runtime's header of that name is found instead
        runtime_replaced[rf.family].push_back(e.relative_path);
        if (const std::shared_ptr<const SourceText> text = load(e))
          account_kernels(*text, e.relative_path, runtime_label(rf.family) + " file that helper_runtime's " +
                                     rf.replacement + " replaces; its own kernels are not translated");
        records.push_back(std::move(rec));
        continue;
      }
      runtime_unsupported[rf.family].push_back(e.relative_path);
    }
    std::shared_ptr<const SourceText> src;
    if (e.kind == FileKind::Header) {
      auto found = header_sources.find(e.relative_path);
      if (found != header_sources.end()) src = found->second;
    } else if (e.kind != FileKind::Symlink) {
      src = load(e);
    }
    if (!src) {
      records.push_back(std::move(rec));
      continue;
    }
    if (e.kind == FileKind::MathWorksRuntime) {
      account_kernels(*src, e.relative_path, runtime_label(classify_runtime_file(e.relative_path, "").family) +
                                " file, a library gc2cl does not map to OpenCL");
    } else if (e.kind == FileKind::Header) {
      account_kernels(*src, e.relative_path, "kernels are translated from the .cu files that define them, not from headers");
    } else {
      account_kernels(*src, e.relative_path, "a file gc2cl copies without translating");
    }
    if (e.kind == FileKind::Header) {
      note_unterminated(*src, &t.diagnostics);
      ApplyOutcome host = engine.apply(Document::from_source(e.relative_path, src), Scope::Host, &hits);
      t.failed = t.failed || host.failed;
      t.diagnostics.insert(t.diagnostics.end(), host.diagnostics.begin(), host.diagnostics.end());
      for (Diagnostic& d : engine.scan_leftovers(host.document, Scope::Host)) {
        t.diagnostics.push_back(std::move(d));
      }
      if (host.document.text() != src->bytes()) {
        emit(e.relative_path, std::move(host.document));
      } else {
        put(OutputFile{e.relative_path, src->bytes()});
      }
      rec.outputs.push_back(e.relative_path);
    } else {
      put(OutputFile{e.relative_path, src->bytes()});
      rec.outputs.push_back(e.relative_path);
      const std::string ext = fs::path(e.relative_path).extension().string();
      // A copied source with its own main() is a program of the user's (a webcam demo), not
      // part of the export's library: linking it in would clash with examples/main.
      if (e.kind == FileKind::Copied && (ext == ".c" || ext == ".cpp") && !defines_main(*src)) {
        other_sources.push_back(e.relative_path);
      }
    }
    records.push_back(std::move(rec));
  }
  if (control.progress) control.progress(inv.files.size(), inv.files.size());
  // One line per MathWorks runtime family: what stands for it, or why it stays untranslated.
  for (const auto& [family, files] : runtime_replaced) {
    Diagnostic d{codes::k_runtime_replaced, Severity::Note, files.front(), 0, 0, "",
                 "MathWorks runtime (" + family + "): " + join_names(files) +
                     " replaced by helper_runtime's own, not emitted", ""};
    t.diagnostics.push_back(std::move(d));
  }
  for (const auto& [family, files] : runtime_unsupported) {
    Diagnostic d{codes::k_runtime_unsupported, Severity::Warning, files.front(), 0, 0, "",
                 "MathWorks runtime (" + family + "): " + join_names(files) +
                     " is a library gc2cl does not map to OpenCL; copied unchanged, not translated",
                 "the generated code that calls it needs that library on the host"};
    t.diagnostics.push_back(std::move(d));
  }
  // Build files, after the copies: a generated file replaces an export file of the same name.
  std::vector<std::string> library_header_dirs;  // examples/ belongs to the example programs
  for (const std::string& d : export_header_dirs(export_dir))
    if (d != "examples" && d.rfind("examples/", 0) != 0) library_header_dirs.push_back(d);
  for (OutputFile& f : generate_build_files(tus, other_sources, target, export_name_of(export_dir),
                                            library_header_dirs)) {
    put(std::move(f));
  }
  if (check && check->compile_cpp && !t.failed && !t.write_failed) {
    // One compiler process per TU, --jobs at once; results joined in TU order (deterministic).
    std::vector<std::vector<Diagnostic>> tu_diags(host_maps.size());
    std::vector<std::map<std::string, std::string>> tu_sdk(host_maps.size());
    std::atomic<std::size_t> next_tu{0};
    auto compile_worker = [&]() {
      for (std::size_t k = next_tu++; k < host_maps.size(); k = next_tu++) {
        check_host_compile(*check, host_maps[k].first, host_maps[k].second, &tu_diags[k], &tu_sdk[k]);
        built(1, 0);
      }
    };
    std::vector<std::thread> compilers;
    const std::size_t n_compilers = std::min(host_maps.size(), static_cast<std::size_t>(std::max(1, control.jobs)));
    for (std::size_t k = 1; k < n_compilers; ++k) compilers.emplace_back(compile_worker);
    compile_worker();
    for (std::thread& th : compilers) th.join();
    std::map<std::string, std::string> sdk_needed;
    for (std::size_t k = 0; k < host_maps.size(); ++k) {
      t.diagnostics.insert(t.diagnostics.end(), tu_diags[k].begin(), tu_diags[k].end());
      for (const auto& [sdk, header] : tu_sdk[k]) sdk_needed.emplace(sdk, header);
    }
    // Once per export: not gc2cl's to provide, and the kernels were verified all the same.
    for (const auto& [sdk, header] : sdk_needed) {
      Diagnostic d;
      d.code = codes::k_host_needs_sdk;
      d.severity = Severity::Note;
      d.message = sdk + ": host code needs " + header + " from that SDK, which gc2cl does not "
                  "provide; the TUs that include it were not compile-checked" +
                  (check->build_cl ? ", the kernels were verified" : "");
      t.diagnostics.push_back(std::move(d));
    }
  }
  // "translated" promises an OpenCL build: without one, kernels are "unverified".
  if (!check || !check->build_cl) {
    t.unverified_reason = check && !check->no_device_reason.empty() ? check->no_device_reason
                                                                     : "not built";
    for (KernelRecord& k : t.kernels)
      if (k.status == "translated") k.status = "unverified";
  }
  sort_diagnostics(&t.diagnostics);
  // The split and the structure scan may both report one problem: keep one copy.
  t.diagnostics.erase(std::unique(t.diagnostics.begin(), t.diagnostics.end(),
                                  [](const Diagnostic& a, const Diagnostic& b) {
                                    return format_diagnostic(a) == format_diagnostic(b);
                                  }),
                      t.diagnostics.end());
  t.verification = clock.total();
  const bool verified = t.verification.cl_builds > 0 || t.verification.cpp_compiles > 0;
  t.report_json = build_report(export_name_of(export_dir), ruleset, target, records, t.kernels,
                               t.diagnostics, hits, docs, t.translation_units,
                               verified ? &t.verification : nullptr);
  put(OutputFile{"gc2cl-report.json", t.report_json});
  t.rule_hits = hits;
  for (const FileRecord& r : records) t.file_outputs.emplace_back(r.source, r.outputs);
  t.file_count = emitted;
  std::stable_sort(t.files.begin(), t.files.end(),
            [](const OutputFile& a, const OutputFile& b) { return a.relative_path < b.relative_path; });
  // A generated build file may have replaced a copied one: keep the last of each path.
  std::vector<OutputFile> unique;
  for (OutputFile& f : t.files) {
    if (!unique.empty() && unique.back().relative_path == f.relative_path) unique.back() = std::move(f);
    else unique.push_back(std::move(f));
  }
  t.files = std::move(unique);
  return t;
}

CommandResult run_translate(const TranslateOptions& options) {
  CommandResult result;
  // 1. The ruleset and target, before any input is read.
  Loaded loaded = load_rules(options.rules);
  if (loaded.ruleset) load_target(options.target, &loaded);
  if (!loaded.errors.empty()) {
    result.diagnostics = std::move(loaded.errors);
    result.exit_code = k_exit_invalid;
    return result;
  }
  // 2. The export and the out-dir.
  Inventory inv = take_inventory(options.export_dir);
  if (!inv.ok) {
    result.diagnostics = std::move(inv.errors);
    result.exit_code = k_exit_invalid;
    return result;
  }
  std::vector<Diagnostic> refusals = check_out_dir(options.export_dir, options.out_dir, options.force);
  for (auto [path, option] : {std::pair{options.report_path, "--report"},
                              std::pair{options.diff_path, "--diff"}}) {
    for (Diagnostic& d : check_side_file(options.export_dir, path, option)) {
      refusals.push_back(std::move(d));
    }
  }
  if (!refusals.empty()) {
    result.diagnostics = std::move(refusals);
    result.exit_code = k_exit_invalid;
    return result;
  }
  // 3. Translate, streaming every output into a temporary folder beside OUT (renamed into place
  //    only when everything succeeded), or nowhere for --dry-run.
  OutDirWriter writer;
  std::string write_error;
  OutputSink sink = [&](const OutputFile&) { return true; };
  if (!options.dry_run) {
    write_error = writer.begin(options.out_dir);
    sink = [&](const OutputFile& f) {
      write_error = writer.write(f);
      return write_error.empty();
    };
  }
  // Verification: the OpenCL device (if any) and the system C++ compiler.
  const bool required = options.check == TranslateOptions::Check::Required;
  const std::unique_ptr<TranslateVerification> verification =
      make_translate_verification(options, loaded.target, inv, writer);
  if (!verification->device_error.empty()) {
    writer.abort();
    result.diagnostics.push_back(error_diag(codes::k_device_unmatched, "", verification->device_error));
    result.exit_code = k_exit_invalid;
    return result;
  }
  BuildCheck& check = verification->check;
  RunControl control;
  control.check = &check;
  control.jobs = options.jobs;
  // Files translated, then builds done, on one line (progress_line.h).
  TranslateProgress progress(options.progress);
  if (progress.enabled()) {
    control.progress = [&progress](std::size_t done, std::size_t total) { progress.files(done, total); };
    control.build_progress = [&progress](int done, int total) { progress.builds(done, total); };
  }
  Translation t;
  if (write_error.empty()) {
    t = translate_export(options.export_dir, *loaded.ruleset, loaded.target,
                         !options.diff_path.empty(), sink, control);
  }
  progress.finish();
  t.verification.cl_cached = verification->hits->cl;
  t.verification.cpp_cached = verification->hits->cpp;
  const std::string verify_time = verification_line(t.verification, options.jobs);
  if (t.failed) {  // nothing was emitted, so nothing went unverified
    t.diagnostics.erase(std::remove_if(t.diagnostics.begin(), t.diagnostics.end(),
                                       [](const Diagnostic& d) {
                                         return d.code == codes::k_check_skipped ||
                                                d.code == codes::k_check_no_platform;
                                       }),
                        t.diagnostics.end());
  }
  result.diagnostics = t.diagnostics;
  if (t.failed) {
    writer.abort();
    result.out = "gc2cl: translation failed; nothing was written\n";
    result.exit_code = k_exit_invalid;
    return result;
  }
  if (options.dry_run) {
    result.out = summary_line(t, "would translate") + "\ngc2cl: --dry-run: nothing written (" +
                 std::to_string(t.file_count) + " files)\n";
    if (!verify_time.empty()) result.out += verify_time + "\n";
    if (options.noise == TranslateOptions::Noise::Verbose) result.out = verbose_lines(t) + result.out;
  } else {
    if (write_error.empty()) write_error = writer.commit();
    if (write_error.empty() && !options.report_path.empty()) {
      write_error = write_file_atomically(options.report_path, t.report_json);
    }
    if (write_error.empty() && !options.diff_path.empty()) {
      write_error = write_file_atomically(options.diff_path, t.diff);
    }
    if (!write_error.empty()) {
      writer.abort();
      result.diagnostics.push_back(error_diag(codes::k_write_failed, options.out_dir, write_error));
      result.exit_code = k_exit_write;
      return result;
    }
    result.out = summary_line(t, "translated") + "\ngc2cl: wrote " + std::to_string(t.file_count) +
                 " files to " + options.out_dir + " (report: gc2cl-report.json)\n";
    if (!verify_time.empty()) result.out += verify_time + "\n";
    if (options.noise == TranslateOptions::Noise::Verbose) result.out = verbose_lines(t) + result.out;
  }
  const auto build_failures =
      std::count_if(t.diagnostics.begin(), t.diagnostics.end(), is_build_failure);
  if (required && verification->missing_platform) {
    result.out += "gc2cl: --check: " + check.no_device_reason + ": nothing could be verified\n";
    result.exit_code = k_exit_strict;
  } else if (build_failures > 0) {
    // The failing kernels are cut and reported either way; --check also fails the run.
    result.out += std::string("gc2cl: ") + (required ? "--check" : "verification") + ": " +
                  std::to_string(build_failures) + " build error" +
                  (build_failures == 1 ? "" : "s") + " in the emitted code\n";
    if (required || options.strict) result.exit_code = k_exit_strict;
  } else if (options.strict &&
      std::any_of(t.diagnostics.begin(), t.diagnostics.end(), counts_as_untranslated)) {
    result.out += "gc2cl: --strict: unsupported constructs or leftovers remain\n";
    result.exit_code = k_exit_strict;
  }
  return result;
}

CommandResult run_scan(const std::string& export_dir, const RulesetChoice& rules,
                       const std::string& target, bool strict) {
  CommandResult result;
  Loaded loaded = load_rules(rules);
  if (loaded.ruleset) load_target(target, &loaded);
  if (!loaded.errors.empty()) {
    result.diagnostics = std::move(loaded.errors);
    result.exit_code = k_exit_invalid;
    return result;
  }
  Inventory inv = take_inventory(export_dir);
  if (!inv.ok) {
    result.diagnostics = std::move(inv.errors);
    result.exit_code = k_exit_invalid;
    return result;
  }
  Translation t = translate_export(export_dir, *loaded.ruleset, loaded.target, false,
                                   [](const OutputFile&) { return true; });
  std::ostringstream o;
  for (const InventoryEntry& e : inv.files) {
    o << file_kind_name(e.kind) << "\t" << e.relative_path << "\n";
  }
  for (const KernelRecord& k : t.kernels) {
    o << "kernel\t" << k.file << ":" << k.line << "\t" << k.cuda_name << "\t" << k.status;
    if (!k.reason.empty()) o << " (" << k.reason << ")";
    o << "\n";
  }
  o << summary_line(t, "would translate") << "\n";
  result.out = o.str();
  result.diagnostics = t.diagnostics;
  if (t.failed) result.exit_code = k_exit_invalid;
  else if (strict && std::any_of(t.diagnostics.begin(), t.diagnostics.end(), counts_as_untranslated))
    result.exit_code = k_exit_strict;
  return result;
}

CommandResult run_rules(const std::string& action, const RulesetChoice& rules) {
  CommandResult result;
  Loaded loaded = load_rules(rules);
  if (!loaded.errors.empty()) {
    result.diagnostics = std::move(loaded.errors);
    result.out = "gc2cl rules " + action + ": the ruleset has " +
                 std::to_string(result.diagnostics.size()) + " error" +
                 (result.diagnostics.size() == 1 ? "" : "s") + "\n";
    result.exit_code = k_exit_invalid;
    return result;
  }
  const Ruleset& rs = *loaded.ruleset;
  std::ostringstream o;
  if (action == "list") {
    for (const std::string& phase : rs.phases) {
      for (const CompiledRule& r : rs.rules) {
        if (rs.phases[static_cast<std::size_t>(r.phase_index)] != phase) continue;
        o << r.id() << "\t" << phase << "\t" << scope_name(r.scope) << "\t" << r.spec.status
          << "\t" << r.spec.description << "\n";
      }
    }
    for (const Leftover& lo : rs.leftovers) {
      o << lo.id << "\tleftovers\t" << scope_name(lo.scope) << "\tcheck\t" << lo.message << "\n";
    }
  } else if (action == "lint") {
    o << "gc2cl rules lint: " << rs.name << ": " << rs.rules.size() << " rules in "
      << rs.phases.size() << " phases, " << rs.leftovers.size() << " leftover checks: OK\n";
  } else if (action == "test") {
    ExampleRun run = run_rule_examples(rs);
    result.diagnostics = run.failures;
    o << "gc2cl rules test: " << rs.name << ": " << run.ran << " examples ran, " << run.failed
      << " failed\n";
    if (!run.ok()) result.exit_code = k_exit_invalid;
  } else {
    result.out = "gc2cl rules: unknown action '" + action + "' (list, test, lint)\n";
    result.exit_code = k_exit_usage;
    return result;
  }
  result.out = o.str();
  return result;
}

}  // namespace gc2cl
