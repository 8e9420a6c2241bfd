#include "pipeline/translate_verification.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/cache_dir.h"
#include "pipeline/cl_worker_pool.h"
#include "pipeline/cl_includes.h"
#include "pipeline/device_identity.h"
#include "pipeline/host_check_cache.h"
#include "pipeline/host_pch.h"
#include "pipeline/verify_outputs.h"
#include "rules/error_codes.h"

namespace gc2cl {

namespace fs = std::filesystem;

std::unique_ptr<TranslateVerification> make_translate_verification(const TranslateOptions& options,
                                                                   const TargetProfile& target,
                                                                   const Inventory& inventory,
                                                                   const OutDirWriter& writer) {
  const bool verify = options.check != TranslateOptions::Check::Off;
  const bool required = options.check == TranslateOptions::Check::Required;
  auto v = std::make_unique<TranslateVerification>();
  // OpenCL builds run in worker processes: a compiler crash or hang fails one build, not gc2cl.
  auto device = std::make_shared<ClWorkerPool>(cl_worker_argv(options.device), std::max(1, options.jobs),
                                               build_timeout_seconds());
  v->cache = std::make_unique<VerifyCache>(gc2cl_cache_dir());
  const VerifyCache& verify_cache = *v->cache;
  auto hits = v->hits;
  BuildCheck& check = v->check;
  bool& missing_platform = v->missing_platform;
  if (!verify) check.no_device_reason = "--no-check";
  if (verify) {
    auto skipped = [&](const std::string& message, Severity severity = Severity::Warning) {
      Diagnostic d;
      d.code = severity == Severity::Error ? codes::k_check_no_platform : codes::k_check_skipped;
      d.severity = severity;
      d.message = message;
      check.notes.push_back(std::move(d));
    };
    const std::string flag = required ? "--check: " : "verification: ";
    // With a recorded identity that still holds, the platform starts only for a build the
    // verification cache does not hold (device_identity.h).
    std::string identity =
        verify_cache.enabled() ? recorded_device_identity(verify_cache, options.device) : "";
    if (identity.empty()) {
      if (device->available() && verify_cache.enabled()) {
        identity = record_device_identity(verify_cache, device->identity(), options.device);
      }
      if (device->selector_unmatched()) {
        v->device_error = device->unavailable_reason();
        return v;
      }
    }
    if (!identity.empty() || device->available()) {
      std::vector<std::string> cl_dirs = {helper_runtime_dir("device")};
      std::string cl_options = "-cl-std=CL1.2 -I " + cl_dirs[0];
      for (const std::string& o : target.build_options) {
        if (o != "-cl-std=CL1.2") cl_options += " " + o;
      }
      const fs::path export_root(options.export_dir);
      std::vector<std::string> header_dirs;  // an export split into src/ and include/ finds both
      for (const std::string& d : export_header_dirs(options.export_dir))
        header_dirs.push_back((export_root / d).string());
      check.build_cl = [device, cl_options, cl_dirs, export_root, header_dirs, identity,
                        hits, &verify_cache](const std::string& text, const std::string& cl_rel,
                                             std::string* log) {
        std::vector<std::string> dirs = cl_dirs;
        dirs.push_back((export_root / cl_rel).parent_path().string());
        dirs.insert(dirs.end(), header_dirs.begin(), header_dirs.end());
        std::string build_options = cl_options;
        for (std::size_t i = 1; i < dirs.size(); ++i) build_options += " -I " + dirs[i];
        // Everything the outcome depends on; the log is kept raw (normalized on every use).
        std::string key = "gc2cl-verify-cl 1\n" + gc2cl_version() + "\n" + identity + "options " +
                          build_options + "\n" + std::to_string(text.size()) + "\n" + text + "\n";
        const bool cacheable = !identity.empty() && append_cl_include_closure(text, dirs, &key);
        bool ok = false;
        if (const auto value = cacheable ? verify_cache.lookup("cl", key) : std::nullopt;
            value && (value->compare(0, 3, "ok\n") == 0 || value->compare(0, 5, "fail\n") == 0)) {
          ok = value->compare(0, 3, "ok\n") == 0;
          *log = value->substr(ok ? 3 : 5);
          ++hits->cl;
        } else {
          // A crash or a timeout is this run's outcome, not the text's: never cached.
          ClBuildOutcome built = device->build(text, build_options);
          ok = built.ok;
          *log = std::move(built.log);
          if (cacheable && !built.abnormal) verify_cache.store("cl", key, (ok ? "ok\n" : "fail\n") + *log);
        }
        *log = normalize_build_log(*log, fs::path(cl_rel).filename().string());
        return ok;
      };
    } else {
      missing_platform = true;
      check.no_device_reason = device->unavailable_reason();
      skipped(flag + device->unavailable_reason() + ": the .cl files were not built, kernels are unverified",
              required ? Severity::Error : Severity::Warning);
    }
    const char* env_cxx = std::getenv("CXX");
    const std::string cxx = env_cxx != nullptr && *env_cxx != '\0' ? env_cxx : "c++";
    if (options.dry_run) {
      if (required) skipped("--check with --dry-run: the .cpp files are not written, their compile was skipped");
    } else if (const ProcessResult version = compiler_version(verify_cache, cxx); !version.ran) {
      skipped(flag + "no C++ compiler '" + cxx + "' (set CXX): the compile of the .cpp files was skipped");
    } else {
      check.out_prefix = writer.tmp_dir();
      const std::string include = helper_runtime_dir("include");
      const std::vector<std::string> header_dirs = export_header_dirs(options.export_dir);
      auto pch = std::make_shared<HelperPch>(cxx, version.output, include,
                                             std::vector<std::string>{"-std=c++17"});
      const auto tus = std::count_if(inventory.files.begin(), inventory.files.end(),
                                     [](const InventoryEntry& e) {
                                       return e.kind == FileKind::CudaTu || e.kind == FileKind::ExampleMain;
                                     });
      pch->prepare_async(tus >= 2);  // one TU gains nothing from making a PCH
      auto host_cache = std::make_shared<HostCheckCache>(verify_cache,
                                                         host_compiler_identity(cxx, version.output));
      const std::vector<std::string> extra_dirs = options.include_dirs;
      check.compile_cpp = [&writer, cxx, include, header_dirs, extra_dirs, pch, host_cache, hits](
                              const std::string& cpp_rel, std::string* output) {
        const std::string tmp = writer.tmp_dir();
        std::vector<std::string> argv = {cxx, "-std=c++17", "-fsyntax-only"};
        argv.insert(argv.end(), {"-I", tmp});
        for (const std::string& d : header_dirs) {
          argv.push_back("-I");
          argv.push_back(d == "." ? tmp : tmp + "/" + d);
        }
        for (const std::string& d : extra_dirs) argv.insert(argv.end(), {"-I", d});
        argv.push_back("-I");
        argv.push_back(include);
        argv.push_back(tmp + "/" + cpp_rel);
        // The PCH only saves time (GCC ignores one that does not fit): not part of the key.
        auto pch_args = [pch]() -> std::vector<std::string> {
          if (pch->dir().empty()) return {};
          return {"-I", pch->dir()};
        };
        const HostCheckResult r = host_cache->check(argv, pch_args, tmp, tmp + "/" + cpp_rel);
        if (r.cached) ++hits->cpp;
        *output = r.process.output;
        if (const std::string why = abnormal_end(r.process, "the C++ compiler"); !why.empty()) {
          *output = k_compiler_ended + why + "\n" + *output;
        }
        return r.process.ran && r.process.status == 0;
      };
    }
  }
  return v;
}

}  // namespace gc2cl
