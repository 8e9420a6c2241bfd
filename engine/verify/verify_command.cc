#include "verify/verify_command.h"

#include <algorithm>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>
#include <re2/re2.h>

#include "file_bytes.h"
#include "pipeline/build_check.h"
#include "pipeline/out_dir.h"
#include "rules/error_codes.h"
#include "verify/entry_point.h"
#include "verify/executables.h"
#include "verify/harness.h"
#include "verify/inputs.h"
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

std::string project_stem(const std::string& export_dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(export_dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::string tail = "_initialize.h";
    if (name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0) {
      return name.substr(0, name.size() - tail.size());
    }
  }
  return "";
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

std::vector<std::string> top_level_sources(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    std::string text;
    if (e.is_regular_file(ec) && (ext == ".cpp" || ext == ".c") && read_file(e.path().string(), &text) &&
        !left_out_of_build(e.path().filename().string(), text)) {
      out.push_back(e.path().filename().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::map<std::string, std::string> kernel_statuses(const std::string& report_path) {
  std::map<std::string, std::string> status;
  std::string text;
  if (!read_file(report_path, &text)) return status;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || !j.contains("kernels")) return status;
  for (const auto& k : j["kernels"]) {
    if (k.contains("cuda_name") && k.contains("status")) {
      status[k["cuda_name"].get<std::string>()] = k["status"].get<std::string>();
    }
  }
  return status;
}

// The MEX gateway's headers are often left out of a copied export while the initialize TU
// still includes them; verify does not build the gateway, so empty headers stand in.
std::string write_missing_gateway_headers(const std::string& export_dir, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const RE2 include("#\\s*include\\s*\"(_coder_\\w+\\.h)\"");
  for (const auto& e : fs::directory_iterator(export_dir, ec)) {
    std::string text;
    if (!e.is_regular_file() || !read_file(e.path().string(), &text)) continue;
    re2::StringPiece in(text);
    std::string name;
    while (RE2::FindAndConsume(&in, include, &name)) {
      if (!fs::exists(fs::path(export_dir) / name, ec)) {
        write_file_atomically((fs::path(dir) / name).string(),
                              "// Empty stand-in (gc2cl verify): the export does not contain " + name + ".\n");
      }
    }
  }
  return dir;
}

void verify_entry(const VerifyOptions& o, const EntryPoint& e, const std::string& work,
                  const std::string& project, bool call_initialize,
                  const std::vector<std::string>& ref_includes, const std::vector<std::string>& ref_libs,
                  const std::vector<std::string>& cl_includes, const std::vector<std::string>& cl_libs,
                  const std::map<std::string, std::vector<KernelRef>>& writers,
                  const std::map<std::string, std::string>& statuses, EntryRecord* rec) {
  const std::string harness = (fs::path(work) / ("harness_" + e.name + ".cpp")).string();
  write_file_atomically(harness, make_harness(e, project, call_initialize));
  const std::string ref_exe = (fs::path(work) / (e.name + ".reference")).string();
  const std::string cl_exe = (fs::path(work) / (e.name + ".translated")).string();
  BuildResult b = link_executable(Flavor::Reference, harness, (fs::path(work) / "obj-reference").string(),
                                  ref_includes, ref_exe, ref_libs);
  if (!b.ok) {
    rec->status = "error";
    rec->reason = "the reference harness does not build:\n" + b.log;
    return;
  }
  b = link_executable(Flavor::Translated, harness, (fs::path(work) / "obj-translated").string(),
                      cl_includes, cl_exe, cl_libs);
  if (!b.ok) {
    rec->status = "error";
    rec->reason = "the translated harness does not build:\n" + b.log;
    return;
  }
  const std::vector<HarnessOutput> outs = harness_outputs(e);
  std::vector<ElemType> types;
  for (const HarnessOutput& h : outs) types.push_back(h.elem);
  const std::vector<std::string> cl_env = {"GC2CL_KERNEL_DIR=" + (fs::path(work) / "translated").string()};
  bool all = true;
  int compared = 0;
  const int runs = o.inputs_file.empty() ? o.runs : 1;
  for (int run = 0; run < runs; ++run) {
    RunRecord rr;
    rr.run = run;
    rr.kind = o.inputs_file.empty() ? run_kind(run) : "user";
    const std::string base = (fs::path(work) / (e.name + "-" + std::to_string(run))).string();
    if (o.inputs_file.empty()) {
      write_file_atomically(base + ".in", make_inputs(e, o.seed, run));
    } else {
      fs::copy_file(o.inputs_file, base + ".in", fs::copy_options::overwrite_existing);
    }
    const RunResult a = run_executable(ref_exe, base + ".in", base + ".reference.out", {}, o.timeout_s);
    // Again with device memory poisoned with 0xff: what differs was never written on the device.
    const RunResult a2 = run_executable(ref_exe, base + ".in", base + ".reference-poisoned.out",
                                        {"GC2CL_REF_POISON=255"}, o.timeout_s);
    const RunResult c = run_executable(cl_exe, base + ".in", base + ".translated.out", cl_env, o.timeout_s);
    std::string ref_bytes, cl_bytes;
    std::vector<std::pair<std::uint64_t, std::string>> ref_out, cl_out, alt_out;
    std::string alt_bytes;
    const bool have_alt = a2.exit_code == 0 && read_file(base + ".reference-poisoned.out", &alt_bytes) &&
                          read_outputs(alt_bytes, types, &alt_out);
    // 76: the reference has no defined answer to compare (an integer division trap, or a call
    // into MATLAB, which the MEX stand-in cannot make).
    if (a.exit_code == 76) {
      rr.not_comparable = true;
      rr.error = a.log;
    } else if (a.exit_code != 0) {
      rr.error = "the reference exited with " + std::to_string(a.exit_code) +
                 (a.exit_code == 124 ? " (timed out)" : "") + (a.log.empty() ? "" : ": " + a.log);
    } else if (c.exit_code != 0) {
      rr.error = "the translation exited with " + std::to_string(c.exit_code) +
                 (c.exit_code == 124 ? " (timed out)" : "") + (c.log.empty() ? "" : ": " + c.log);
    } else if (!read_file(base + ".reference.out", &ref_bytes) || !read_outputs(ref_bytes, types, &ref_out)) {
      rr.error = "the reference's output file is malformed";
    } else if (!read_file(base + ".translated.out", &cl_bytes) || !read_outputs(cl_bytes, types, &cl_out)) {
      rr.error = "the translation's output file is malformed";
    }
    rr.pass = rr.error.empty();
    if (rr.pass) {
      for (std::size_t i = 0; i < outs.size(); ++i) {
        OutputResult r;
        const std::string* alt =
            have_alt && alt_out[i].first == ref_out[i].first ? &alt_out[i].second : nullptr;
        r.comparison = compare_output(outs[i].name, outs[i].elem, ref_out[i].first, ref_out[i].second,
                                      cl_out[i].first, cl_out[i].second, o.tolerance, alt);
        r.kernels = writers_of(writers, outs[i].name);
        for (const KernelRef& k : r.kernels) {
          const auto s = statuses.find(k.name);
          r.kernel_status.push_back(s == statuses.end() ? "unknown" : s->second);
        }
        rr.pass = rr.pass && r.comparison.pass;
        rr.outputs.push_back(std::move(r));
      }
    }
    all = all && (rr.pass || rr.not_comparable);
    compared += rr.not_comparable ? 0 : 1;
    rec->runs.push_back(std::move(rr));
  }
  rec->status = all && compared > 0 ? "pass" : "fail";
}

}  // namespace

CommandResult run_verify(const VerifyOptions& o) {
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
  std::vector<std::string> ref_includes = {ref_dir.string(), reference_include_dir(),
                                           helper_runtime_dir("include")};
  std::vector<std::string> cl_includes = {(w / "translated").string(), helper_runtime_dir("include")};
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
  const std::vector<std::string> cl_sources = top_level_sources((w / "translated").string());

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
                                    (w / "obj-reference").string(), ref_includes);
    if (!b.ok) {
      build_error = "the reference does not build: " + b.log;
      result.diagnostics.push_back(error(codes::k_verify_reference, o.export_dir, build_error));
    } else {
      b = compile_objects(Flavor::Translated, (w / "translated").string(), cl_sources,
                          (w / "obj-translated").string(), cl_includes);
      if (!b.ok) {
        build_error = "the translation does not build: " + b.log;
        result.diagnostics.push_back(error(codes::k_verify_translated, o.export_dir, build_error));
      }
    }
  }
  const std::string project = project_stem(o.export_dir);
  const bool call_initialize = !project.empty() && main_calls_initialize(o.export_dir, project);
  const auto writers = output_writers(o.export_dir);
  const auto statuses = kernel_statuses((w / "translated" / "gc2cl-report.json").string());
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
                   writers, statuses, &rec);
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
  result.out = verify_summary(record, o.report_path);
  if (temporary) fs::remove_all(work, ec);
  if (result.exit_code == k_exit_ok && !record.all_pass()) result.exit_code = k_exit_strict;
  return result;
}

}  // namespace gc2cl
