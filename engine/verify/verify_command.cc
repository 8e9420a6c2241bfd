#include "verify/verify_command.h"

#include <algorithm>
#include <chrono>
#include <set>

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include <re2/re2.h>

#include "file_bytes.h"
#include "pipeline/build_check.h"
#include "pipeline/opencl_devices.h"
#include "pipeline/out_dir.h"
#include "pipeline/progress_line.h"
#include "rules/error_codes.h"
#include "verify/entry_point.h"
#include "verify/executables.h"
#include "verify/export_layout.h"
#include "verify/harness.h"
#include "verify/inputs.h"
#include "verify/kernel_coverage.h"
#include "verify/output_writers.h"
#include "verify/reference_sources.h"
#include "verify/verify_report.h"

namespace fs = std::filesystem;

namespace gc2cl {

namespace {

constexpr const char* k_marker = ".gc2cl-verify";

Diagnostic error(const char* code, const std::string& file, const std::string& message,
                 const std::string& hint = "") {
  return {code, Severity::Error, file, 0, 0, "verify", message, hint};
}

// A fresh work folder: the one given (empty, or one verify made before, which is cleared) or a
// new temporary one.
bool prepare_work_dir(const VerifyOptions& o, std::string* dir, bool* temporary, Diagnostic* err) {
  std::error_code ec;
  if (o.work_dir.empty()) {
    std::string tmpl = (fs::temp_directory_path(ec) / "gc2cl-verify-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) {
      *err = error(codes::k_write_failed, tmpl, "cannot create a temporary work folder");
      return false;
    }
    *dir = tmpl;
    *temporary = true;
  } else {
    *dir = o.work_dir;
    *temporary = false;
    if (fs::exists(*dir, ec)) {
      const bool empty = fs::is_directory(*dir, ec) && fs::is_empty(*dir, ec);
      if (!empty && !fs::exists(fs::path(*dir) / k_marker, ec)) {
        *err = error(codes::k_out_refused, *dir,
                     "work folder exists and was not made by gc2cl verify",
                     "name a new or empty folder with -o");
        return false;
      }
      fs::remove_all(*dir, ec);
    }
    fs::create_directories(*dir, ec);
    if (ec) {
      *err = error(codes::k_write_failed, *dir, "cannot create the work folder: " + ec.message());
      return false;
    }
  }
  write_file_atomically((fs::path(*dir) / k_marker).string(), "gc2cl verify work folder\n");
  return true;
}

// GPU Coder's example main calls <project>_initialize() itself when the entry points do not.
bool main_calls_initialize(const std::string& export_dir, const std::string& project) {
  for (const char* m : {"examples/main.cu", "examples/main.cpp", "examples/main.c"}) {
    std::string text;
    if (read_file((fs::path(export_dir) / m).string(), &text) &&
        text.find(project + "_initialize()") != std::string::npos) {
      return true;
    }
  }
  return false;
}

// The translated sources to compile, relative to the out-dir: each source folder's (the export's
// own layout, mirrored), examples and MEX gateways left out.
std::vector<std::string> translated_sources(const std::string& export_dir, const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const std::string& folder : source_folders(export_dir)) {
    std::vector<std::string> here;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / folder, ec)) {
      const std::string ext = e.path().extension().string();
      std::string text;
      if (e.is_regular_file(ec) && (ext == ".cpp" || ext == ".c") && read_file(e.path().string(), &text) &&
          !left_out_of_build(e.path().filename().string(), text)) {
        here.push_back((fs::path(folder) / e.path().filename()).string());
      }
    }
    std::sort(here.begin(), here.end());
    out.insert(out.end(), here.begin(), here.end());
  }
  return out;
}

// The folder the translated .cl files are in (the runtime looks in one): the first source folder
// that holds one.
std::string kernel_dir(const std::string& export_dir, const std::string& dir) {
  std::error_code ec;
  for (const std::string& folder : source_folder_paths(export_dir, dir)) {
    for (const auto& e : fs::directory_iterator(folder, ec)) {
      if (e.path().extension() == ".cl") return folder;
    }
  }
  return dir;
}

// The MEX gateway's headers are often left out of a copied export while the initialize TU
// still includes them; verify does not build the gateway, so empty headers stand in.
std::string write_missing_gateway_headers(const std::string& export_dir, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const RE2 include("#\\s*include\\s*\"(_coder_\\w+\\.h)\"");
  const std::vector<std::string> folders = source_folder_paths(export_dir, export_dir);
  const auto exists_in_export = [&](const std::string& name) {
    return std::any_of(folders.begin(), folders.end(),
                       [&](const std::string& f) { std::error_code e; return fs::exists(fs::path(f) / name, e); });
  };
  for (const std::string& folder : folders) {
    for (const auto& e : fs::directory_iterator(folder, ec)) {
      std::string text;
      if (!e.is_regular_file() || !read_file(e.path().string(), &text)) continue;
      re2::StringPiece in(text);
      std::string name;
      while (RE2::FindAndConsume(&in, include, &name)) {
        if (!exists_in_export(name)) {
          write_file_atomically((fs::path(dir) / name).string(),
                                "// Empty stand-in (gc2cl verify): the export does not contain " + name + ".\n");
        }
      }
    }
  }
  return dir;
}

// Why an executable did not give an answer: which one, how it ended, and the kernel it launched
// last (so a crash inside a kernel names it).
std::string exit_failure(const std::string& side, const std::string& exe, const RunResult& r,
                         const LaunchLog& launches) {
  std::string s = side + " (" + fs::path(exe).filename().string() + ")";
  if (r.exit_code == k_sanitizer_exit) {
    const std::string summary = sanitizer_summary(r.log);
    s += std::string(" stopped at a sanitizer finding, ") +
         (side == "the reference" ? "in the export's own code" : "not in the reference: a translation bug") +
         (summary.empty() ? "" : " (" + summary + ")");
  } else if (r.exit_code == 124) {
    s += " timed out";
  } else if (r.exit_code > 128) {
    const int sig = r.exit_code - 128;
    const char* name = strsignal(sig);
    s += " crashed (signal " + std::to_string(sig) + (name != nullptr ? std::string(", ") + name : "") + ")";
  } else {
    s += " exited with " + std::to_string(r.exit_code);
  }
  s += launches.last.empty() ? "; it had launched no kernel" : "; last kernel launched: " + launches.last;
  if (r.exit_code == k_sanitizer_exit) return s;  // the summary said it; the full log is in the work folder
  return s + (r.log.empty() ? "" : ": " + r.log);
}

// The harness's OUT.time (nanoseconds), in seconds; -1 when it is missing.
double call_seconds(const std::string& path) {
  std::string text;
  if (!read_file(path, &text)) return -1;
  char* end = nullptr;
  const double ns = std::strtod(text.c_str(), &end);
  return end == text.c_str() ? -1 : ns * 1e-9;
}

struct EntryContext {
  const VerifyOptions* options;
  std::string work, ref_exe, cl_exe, kernel_dir;
  std::vector<HarnessOutput> outs;
  std::vector<ElemType> types;
  const std::map<std::string, std::vector<KernelRef>>* writers;
  const KernelCatalog* catalog;
};

// One run: both executables on the same input file, then every output compared, and the kernels
// each launched.
// `inputs` are the run's input bytes; nullptr: the user's --inputs file.
RunRecord run_once(const EntryContext& x, const EntryPoint& e, int run, const std::string& kind,
                   const std::string* inputs) {
  const VerifyOptions& o = *x.options;
  RunRecord rr;
  rr.run = run;
  rr.kind = kind;
  const std::string base = (fs::path(x.work) / (e.name + "-" + std::to_string(run))).string();
  if (inputs != nullptr) {
    write_file_atomically(base + ".in", *inputs);
  } else {
    fs::copy_file(o.inputs_file, base + ".in", fs::copy_options::overwrite_existing);
  }
  const std::string ref_log = base + ".reference.launches", cl_log = base + ".translated.launches";
  std::error_code ec;
  fs::remove(ref_log, ec);
  fs::remove(cl_log, ec);
  const auto env = [&](std::vector<std::string> v) {
    if (o.sanitize) {
      for (const std::string& var : sanitizer_environment()) v.push_back(var);
    }
    return v;
  };
  const RunResult a = run_executable(x.ref_exe, base + ".in", base + ".reference.out",
                                     env({"GC2CL_LAUNCH_LOG=" + ref_log}), o.timeout_s);
  // Again with device memory poisoned with 0xff: what differs was never written on the device.
  const RunResult a2 = run_executable(x.ref_exe, base + ".in", base + ".reference-poisoned.out",
                                      env({"GC2CL_REF_POISON=255"}), o.timeout_s);
  const RunResult c = run_executable(
      x.cl_exe, base + ".in", base + ".translated.out",
      env([&] {
        std::vector<std::string> v = {"GC2CL_KERNEL_DIR=" + x.kernel_dir, "GC2CL_LAUNCH_LOG=" + cl_log};
        v.insert(v.end(), o.device_env.begin(), o.device_env.end());
        return v;
      }()), o.timeout_s);
  // Accuracy mode: the reference again rounding upward and downward, for its own rounding error.
  std::vector<std::string> rounded_bytes;
  const bool accuracy = o.tolerance.rtol <= 0.0 && o.tolerance.accuracy > 0.0 && a.exit_code == 0;
  for (const char* mode : {"upward", "downward"}) {
    if (!accuracy) break;
    const std::string out = base + ".reference-" + mode + ".out";
    std::string bytes;
    if (run_executable(x.ref_exe, base + ".in", out, env({std::string("GC2CL_REF_ROUNDING=") + mode}),
                       o.timeout_s).exit_code == 0 &&
        read_file(out, &bytes)) {
      rounded_bytes.push_back(std::move(bytes));
    }
  }
  std::vector<std::vector<std::pair<std::uint64_t, std::string>>> rounded_out;
  for (const std::string& bytes : rounded_bytes) {
    std::vector<std::pair<std::uint64_t, std::string>> outs;
    if (read_outputs(bytes, x.types, &outs)) rounded_out.push_back(std::move(outs));
  }
  rr.reference_launches = read_launch_log(ref_log, *x.catalog);
  rr.translated_launches = read_launch_log(cl_log, *x.catalog);
  std::string ref_bytes, cl_bytes, alt_bytes;
  std::vector<std::pair<std::uint64_t, std::string>> ref_out, cl_out, alt_out;
  const bool have_alt = a2.exit_code == 0 && read_file(base + ".reference-poisoned.out", &alt_bytes) &&
                        read_outputs(alt_bytes, x.types, &alt_out);
  // 76: the reference has no defined answer to compare (an integer division trap, or a call
  // into MATLAB, which the MEX stand-in cannot make).
  if (a.exit_code == 76) {
    rr.not_comparable = true;
    rr.error = a.log;
  } else if (a.exit_code == k_sanitizer_exit && o.sanitize) {
    // Undefined behaviour in the export's own code: no defined answer, as above.
    rr.not_comparable = true;
    rr.error = exit_failure("the reference", x.ref_exe, a, rr.reference_launches);
  } else if (a.exit_code != 0) {
    rr.error = exit_failure("the reference", x.ref_exe, a, rr.reference_launches);
  } else if (c.exit_code != 0) {
    rr.error = exit_failure("the translation", x.cl_exe, c, rr.translated_launches);
  } else if (!read_file(base + ".reference.out", &ref_bytes) || !read_outputs(ref_bytes, x.types, &ref_out)) {
    rr.error = "the reference's output file is malformed";
  } else if (!read_file(base + ".translated.out", &cl_bytes) || !read_outputs(cl_bytes, x.types, &cl_out)) {
    rr.error = "the translation's output file is malformed";
  }
  rr.pass = rr.error.empty();
  if (!rr.pass) return rr;
  rr.reference_seconds = call_seconds(base + ".reference.out.time");
  rr.translated_seconds = call_seconds(base + ".translated.out.time");
  for (std::size_t i = 0; i < x.outs.size(); ++i) {
    OutputResult r;
    const std::string* alt = have_alt && alt_out[i].first == ref_out[i].first ? &alt_out[i].second : nullptr;
    std::vector<const std::string*> rounded;
    for (const auto& outs : rounded_out) {
      if (outs[i].first == ref_out[i].first) rounded.push_back(&outs[i].second);
    }
    r.comparison = compare_output(x.outs[i].name, x.outs[i].elem, ref_out[i].first, ref_out[i].second,
                                  cl_out[i].first, cl_out[i].second, o.tolerance, alt, rounded);
    r.kernels = writers_of(*x.writers, x.outs[i].name);
    for (const KernelRef& k : r.kernels) {
      const auto st = x.catalog->status_of.find(k.name);
      r.kernel_status.push_back(st == x.catalog->status_of.end() ? "unknown" : st->second);
    }
    rr.pass = rr.pass && r.comparison.pass;
    rr.outputs.push_back(std::move(r));
  }
  // Other kernels on the two sides: they did not compute the same thing, whatever the outputs say.
  rr.coverage_error = launch_difference(rr.reference_launches, rr.translated_launches);
  if (!rr.coverage_error.empty()) rr.pass = false;
  // A run that checked no value, or ran none of the export's kernels, verified nothing of the
  // translation. (An export without kernels, all library calls, is judged by its values alone.)
  const bool no_kernel = rr.reference_launches.kernels.empty() && !x.catalog->cuda_names.empty();
  if (rr.pass && (rr.values_compared() == 0 || no_kernel)) {
    rr.pass = false;
    rr.not_comparable = true;
    rr.error = rr.values_compared() == 0 ? "compared no value" : "launched no kernel of the export";
  }
  return rr;
}

// Coverage-directed inputs: while some of the export's kernels stayed unlaunched and the budget
// lasts, try structured input families on the reference alone (its launch log is the signal), and
// keep every input that launches a kernel no run launched before as a full run (both sides,
// compared). Kernels another entry point launches can never be reached from this one: the budget
// bounds that search.
template <class Keep>
void search_coverage(const EntryContext& x, const EntryPoint& e, int first_run, std::set<std::string>* covered,
                     EntryRecord* rec, Keep keep) {
  const VerifyOptions& o = *x.options;
  const auto start = std::chrono::steady_clock::now();
  const auto left = [&] {
    return o.budget_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const auto uncovered = [&] {
    return std::any_of(x.catalog->cuda_names.begin(), x.catalog->cuda_names.end(),
                       [&](const std::string& k) { return covered->count(k) == 0; });
  };
  int run = first_run;
  const std::string probe = (fs::path(x.work) / (e.name + "-search")).string();
  for (int attempt = 0; uncovered() && left() > 0; ++attempt) {
    std::string kind;
    const std::string inputs = make_search_inputs(e, o.seed, attempt, &kind);
    write_file_atomically(probe + ".in", inputs);
    std::error_code ec;
    fs::remove(probe + ".launches", ec);
    const int limit = std::max(1, std::min(o.timeout_s, static_cast<int>(left()) + 1));
    const RunResult r = run_executable(x.ref_exe, probe + ".in", probe + ".out",
                                       {"GC2CL_LAUNCH_LOG=" + probe + ".launches"}, limit);
    ++rec->search_attempts;
    if (r.exit_code != 0) continue;
    const LaunchLog log = read_launch_log(probe + ".launches", *x.catalog);
    if (std::all_of(log.kernels.begin(), log.kernels.end(), [&](const std::string& k) { return covered->count(k) != 0; })) {
      continue;
    }
    keep(run_once(x, e, run++, kind, &inputs));
  }
  rec->search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void verify_entry(const VerifyOptions& o, const EntryPoint& e, const std::string& work,
                  const std::string& project, bool call_initialize,
                  const std::vector<std::string>& ref_includes, const std::vector<std::string>& ref_libs,
                  const std::vector<std::string>& cl_includes, const std::vector<std::string>& cl_libs,
                  const std::map<std::string, std::vector<KernelRef>>& writers,
                  const KernelCatalog& catalog, EntryRecord* rec) {
  const std::string harness = (fs::path(work) / ("harness_" + e.name + ".cpp")).string();
  write_file_atomically(harness, make_harness(e, project, call_initialize));
  EntryContext x{&o, work, (fs::path(work) / (e.name + ".reference")).string(),
                 (fs::path(work) / (e.name + ".translated")).string(),
                 kernel_dir(o.export_dir, (fs::path(work) / "translated").string()), harness_outputs(e), {},
                 &writers, &catalog};
  BuildResult b = link_executable(Flavor::Reference, harness, (fs::path(work) / "obj-reference").string(),
                                  ref_includes, x.ref_exe, ref_libs, o.sanitize);
  if (!b.ok) {
    rec->status = "error";
    rec->reason = "the reference harness does not build:\n" + b.log;
    return;
  }
  b = link_executable(Flavor::Translated, harness, (fs::path(work) / "obj-translated").string(),
                      cl_includes, x.cl_exe, cl_libs, o.sanitize);
  if (!b.ok) {
    rec->status = "error";
    rec->reason = "the translated harness does not build:\n" + b.log;
    return;
  }
  for (const HarnessOutput& h : x.outs) x.types.push_back(h.elem);
  bool all = true;
  int compared = 0;
  const int runs = o.inputs_file.empty() ? o.runs : 1;
  std::set<std::string> covered;
  auto keep = [&](RunRecord rr) {
    covered.insert(rr.reference_launches.kernels.begin(), rr.reference_launches.kernels.end());
    all = all && (rr.pass || rr.not_comparable);
    compared += rr.not_comparable ? 0 : 1;
    rec->runs.push_back(std::move(rr));
  };
  for (int run = 0; run < runs; ++run) {
    if (o.on_progress) o.on_progress("verify " + e.name + ": run " + std::to_string(run + 1) + "/" + std::to_string(runs));
    if (o.inputs_file.empty()) {
      const std::string inputs = make_inputs(e, o.seed, run);
      keep(run_once(x, e, run, run_kind(run), &inputs));
    } else {
      keep(run_once(x, e, run, "user", nullptr));
    }
  }
  if (o.inputs_file.empty()) search_coverage(x, e, runs, &covered, rec, keep);
  // No run that could be compared: nothing verified, which is neither a pass nor a mismatch.
  const bool none = compared == 0 && !rec->runs.empty() &&
                    std::all_of(rec->runs.begin(), rec->runs.end(), [](const RunRecord& r) { return r.not_comparable; });
  rec->status = none ? "not_compared" : all && compared > 0 ? "pass" : "fail";
}

}  // namespace

CommandResult run_verify(const VerifyOptions& options) {
  VerifyOptions o = options;
  ProgressLine line(o.progress);
  if (line.enabled()) o.on_progress = [&line](const std::string& text) { line.show(text, true); };
  CommandResult result;
  std::error_code ec;
  if (!fs::is_directory(o.export_dir, ec)) {
    result.diagnostics.push_back(error(codes::k_input, o.export_dir, "export folder not found"));
    result.exit_code = k_exit_invalid;
    return result;
  }
  RulesetLoadResult reference_rules = load_ruleset(reference_ruleset_dir(), {});
  if (!reference_rules.ok()) {
    result.diagnostics = reference_rules.errors;
    result.exit_code = k_exit_invalid;
    return result;
  }
  std::vector<EntryPoint> entries = find_entry_points(o.export_dir, &result.diagnostics);
  if (!o.entry.empty()) {
    std::vector<EntryPoint> chosen;
    for (EntryPoint& e : entries) {
      if (e.name == o.entry) chosen.push_back(std::move(e));
    }
    if (chosen.empty()) {
      result.diagnostics.push_back(error(codes::k_verify_no_entry, o.export_dir,
                                         "no entry point '" + o.entry + "' in the export"));
    }
    entries = std::move(chosen);
  } else {
    entries.erase(std::remove_if(entries.begin(), entries.end(), [](const EntryPoint& e) { return e.internal; }),
                  entries.end());
  }
  if (entries.empty()) {
    result.exit_code = k_exit_invalid;
    return result;
  }
  if (!o.inputs_file.empty()) {
    // A user's input file: for one entry point, of exactly the size its parameters take.
    std::string file;
    const bool readable = read_file(o.inputs_file, &file);
    const std::uint64_t size = file.size();
    std::string why;
    if (!readable) why = "cannot be read";
    else if (entries.size() != 1) why = "needs --entry NAME (the export has several entry points)";
    else if (!entries[0].unsupported.empty()) why = "is for an entry point verify cannot drive: " + entries[0].unsupported;
    else if (size != input_bytes(entries[0], file)) {
      why = "has " + std::to_string(size) + " bytes; '" + entries[0].name + "' takes " +
            std::to_string(input_bytes(entries[0], file)) +
            " (every input and in/out parameter in prototype order, little-endian)";
    }
    if (!why.empty()) {
      result.diagnostics.push_back(error(codes::k_input, o.inputs_file, "--inputs file " + why));
      result.exit_code = k_exit_invalid;
      return result;
    }
  }

  std::string work;
  bool temporary = false;
  Diagnostic err;
  if (!prepare_work_dir(o, &work, &temporary, &err)) {
    result.diagnostics.push_back(err);
    result.exit_code = k_exit_invalid;
    return result;
  }
  const fs::path w(work);

  // The translation, exactly as `gc2cl translate` makes it.
  TranslateOptions t;
  t.export_dir = o.export_dir;
  t.out_dir = (w / "translated").string();
  t.rules = o.rules;
  t.target = o.target;
  t.noise = TranslateOptions::Noise::Quiet;
  t.progress = o.progress;
  t.device = o.device;
  for (const std::string& d : o.include_dirs) t.include_dirs.push_back(fs::absolute(d).string());
  CommandResult translated = run_translate(t);
  bool no_platform = false;
  for (Diagnostic& d : translated.diagnostics) {
    if (d.code == codes::k_check_skipped && d.message.find("no OpenCL") != std::string::npos) no_platform = true;
    if (d.severity == Severity::Error) result.diagnostics.push_back(std::move(d));
  }
  if (no_platform) {
    // The translation cannot run here: nothing can be verified (not a pass, not a mismatch).
    result.diagnostics.push_back(error(codes::k_check_no_platform, o.export_dir,
                                       "no OpenCL platform: the translation cannot run, nothing verified"));
    result.exit_code = k_exit_strict;
    if (temporary) fs::remove_all(work, ec);
    return result;
  }
  if (translated.exit_code != k_exit_ok) {
    result.exit_code = translated.exit_code;
    return result;
  }
  // --device: the translated executables run on the device the build check used.
  if (!o.device.empty()) o.device_env = helper_runtime_device_env(o.device);

  // The reference.
  ReferenceSources ref = make_reference_sources(o.export_dir, *reference_rules.ruleset);
  result.diagnostics.insert(result.diagnostics.end(), ref.diagnostics.begin(), ref.diagnostics.end());
  if (ref.failed) {
    result.exit_code = k_exit_invalid;
    return result;
  }
  const fs::path ref_dir = w / "reference";
  for (const OutputFile& f : ref.files) {
    fs::create_directories((ref_dir / f.relative_path).parent_path(), ec);
    write_file_atomically((ref_dir / f.relative_path).string(), f.bytes);
  }
  // Each source folder of the export's layout (src/, include/) is on both include paths.
  std::vector<std::string> ref_includes = source_folder_paths(o.export_dir, ref_dir.string());
  std::vector<std::string> cl_includes = source_folder_paths(o.export_dir, (w / "translated").string());
  ref_includes.insert(ref_includes.end(), {reference_include_dir(), helper_runtime_dir("include")});
  cl_includes.push_back(helper_runtime_dir("include"));
  // Last: the MATLAB runtime stand-ins (emlrt.h, mex.h) MEX-target code includes, and empty
  // MEX gateway headers (_coder_NAME_mex.h/_api.h) where the export includes ones it lacks.
  std::vector<std::string> extra = o.include_dirs;
  extra.push_back(write_missing_gateway_headers(o.export_dir, (w / "gateway-stand-ins").string()));
  extra.push_back((fs::path(reference_include_dir()) / "mex").string());
  for (const std::string& d : extra) {
    const std::string abs = fs::absolute(d, ec).string();
    ref_includes.push_back(abs);
    cl_includes.push_back(abs);
  }
  const std::vector<std::string> cl_sources = translated_sources(o.export_dir, (w / "translated").string());

  VerifyRecord record;
  record.export_dir = o.export_dir;
  record.ruleset = o.rules.ruleset_dir;
  record.target = o.target;
  record.seed = o.seed;
  record.runs = o.runs;
  record.tolerance = o.tolerance;

  std::string build_error;
  if (!ref.unsupported.empty()) {
    build_error = ref.unsupported;
  } else {
    BuildResult b = compile_objects(Flavor::Reference, ref_dir.string(), ref.compile,
                                    (w / "obj-reference").string(), ref_includes, o.sanitize);
    if (!b.ok) {
      build_error = "the reference does not build: " + b.log;
      result.diagnostics.push_back(error(codes::k_verify_reference, o.export_dir, build_error));
    } else {
      b = compile_objects(Flavor::Translated, (w / "translated").string(), cl_sources,
                          (w / "obj-translated").string(), cl_includes, o.sanitize);
      if (!b.ok) {
        build_error = "the translation does not build: " + b.log;
        result.diagnostics.push_back(error(codes::k_verify_translated, o.export_dir, build_error));
      }
    }
  }
  const std::string project = project_name(o.export_dir);
  const bool call_initialize = !project.empty() && main_calls_initialize(o.export_dir, project);
  const auto writers = output_writers(o.export_dir);
  const KernelCatalog catalog = read_kernel_catalog((w / "translated" / "gc2cl-report.json").string());
  record.kernels = catalog.cuda_names;
  const std::vector<std::string> cl_libs =
      translated_libraries((w / "translated").string(), cl_sources);
  for (const EntryPoint& e : entries) {
    EntryRecord rec;
    rec.name = e.name;
    rec.header = e.header;
    rec.line = e.line;
    if (!e.unsupported.empty()) {
      rec.status = "unsupported";
      rec.reason = e.unsupported;
      result.diagnostics.push_back({codes::k_verify_unsupported, Severity::Warning, e.header, e.line, 0,
                                    "verify", "entry point '" + e.name + "' not verified: " + e.unsupported, ""});
    } else if (!build_error.empty()) {
      rec.status = ref.unsupported.empty() ? "error" : "unsupported";
      rec.reason = build_error;
    } else {
      verify_entry(o, e, work, project, call_initialize, ref_includes, ref.libraries, cl_includes, cl_libs,
                   writers, catalog, &rec);
      if (rec.status == "error") {
        result.diagnostics.push_back(error(codes::k_verify_run, e.header, rec.reason));
      }
    }
    record.entries.push_back(std::move(rec));
  }

  const std::string report_error = write_file_atomically(o.report_path, verify_report_json(record));
  if (!report_error.empty()) {
    result.diagnostics.push_back(error(codes::k_write_failed, o.report_path, report_error));
    result.exit_code = k_exit_write;
  }
  line.finish();
  result.out = verify_summary(record, o.report_path);
  if (temporary) fs::remove_all(work, ec);
  if (result.exit_code == k_exit_ok && !record.all_pass()) result.exit_code = k_exit_strict;
  return result;
}

}  // namespace gc2cl
