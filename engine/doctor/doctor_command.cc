#include "doctor/doctor_command.h"

#include <nlohmann/json.hpp>

#include <sstream>

#include "doctor/host_tools.h"
#include "doctor/profile_fit.h"
#include "pipeline/cache_command.h"
#include "pipeline/cache_limit.h"
#include "pipeline/opencl_devices.h"

namespace gc2cl {
namespace {

// The extensions that change what a translation may use, with doctor's short names.
const std::pair<const char*, const char*> k_extensions[] = {
    {"fp64", "cl_khr_fp64"},
    {"fp16", "cl_khr_fp16"},
    {"sub-groups", "cl_khr_subgroups"},
    {"64-bit atomics", "cl_khr_int64_base_atomics"},
    {"64-bit atomics (extended)", "cl_khr_int64_extended_atomics"},
};

bool is_emulation(const OptionalLibrary& lib) { return lib.used_for.compare(0, 7, "gc2cl::") == 0; }

struct Findings {
  ClInventory cl = list_cl_devices();
  std::vector<TargetProfile> profiles = builtin_target_profiles();
  HostCompiler compiler = host_compiler();
  std::vector<OptionalLibrary> libraries = optional_libraries(compiler);
  CacheInfo cache;
};

std::string text(const Findings& f) {
  std::ostringstream o;
  o << "gc2cl " << gc2cl_version() << " doctor\n";
  std::size_t devices = 0;
  for (const ClPlatform& p : f.cl.platforms) devices += p.devices.size();
  if (devices == 0) {
    o << "OpenCL: " << (f.cl.why.empty() ? "no OpenCL device" : f.cl.why)
      << ": translate leaves kernels unverified, verify cannot run translations\n";
  } else {
    o << "OpenCL: " << f.cl.platforms.size() << " platform(s), " << devices << " device(s)\n";
  }
  for (const ClPlatform& p : f.cl.platforms) {
    o << "  platform " << p.index << ": " << p.name << " (" << p.vendor << "; " << p.version << ")\n";
    for (const ClDevice& d : p.devices) {
      o << "    device " << d.index << ": " << d.name << " (" << d.type << ", " << d.compute_units
        << " compute units)\n";
      o << "      " << d.version << "; " << d.opencl_c_version << "; " << d.profile << "; driver "
        << d.driver_version << "\n      ";
      bool first = true;
      for (const auto& [label, ext] : k_extensions) {
        o << (first ? "" : ", ") << label << " " << (d.has_extension(ext) ? "yes" : "no");
        first = false;
      }
      o << "\n      max parameter size " << d.max_parameter_size << " bytes, max work-group size "
        << d.max_work_group_size << "\n";
      std::string fits, misses;
      for (const TargetProfile& t : f.profiles) {
        const std::vector<std::string> short_of = profile_shortfalls(t, d);
        if (short_of.empty()) {
          fits += (fits.empty() ? "" : ", ") + t.name;
          continue;
        }
        misses += "      not " + t.name + ": lacks";
        for (std::size_t i = 0; i < short_of.size(); ++i) misses += (i ? ", " : " ") + short_of[i];
        misses += "\n";
      }
      o << "      target profiles: " << (fits.empty() ? "none" : fits) << "\n" << misses;
    }
  }
  o << "host compiler: " << f.compiler.command << (f.compiler.from_env ? " ($CXX)" : " (CXX unset)") << ": "
    << (f.compiler.found ? f.compiler.version : "not found: translate skips the .cpp compile check") << "\n";
  o << "optional libraries:\n";
  for (const OptionalLibrary& lib : f.libraries) {
    o << "  " << lib.name << " (" << lib.used_for << "): ";
    o << (lib.found ? "lib" + lib.library + " at " + lib.path : "lib" + lib.library + " not found");
    if (is_emulation(lib)) o << (lib.emulation_built ? "; emulation built" : "; emulation not built");
    o << "\n";
  }
  if (f.cache.dir.empty()) {
    o << "cache: none (none of GC2CL_CACHE_DIR, XDG_CACHE_HOME, HOME is set)\n";
  } else {
    o << "cache: " << f.cache.dir << "\n";
    for (const CacheAreaInfo& a : f.cache.areas)
      o << "  " << a.name << ": " << a.entries << (a.entries == 1 ? " entry, " : " entries, ")
        << human_size(a.bytes) << (a.name == "verify" ? " (cap " + human_size(f.cache.cap) + ")" : "") << "\n";
  }
  return o.str();
}

nlohmann::json json(const Findings& f) {
  using nlohmann::json;
  json platforms = json::array();
  for (const ClPlatform& p : f.cl.platforms) {
    json devices = json::array();
    for (const ClDevice& d : p.devices) {
      json ext = json::object();
      for (const auto& [label, name] : k_extensions) ext[name] = d.has_extension(name);
      json fits = json::array(), misses = json::object();
      for (const TargetProfile& t : f.profiles) {
        const std::vector<std::string> short_of = profile_shortfalls(t, d);
        if (short_of.empty()) fits.push_back(t.name);
        else misses[t.name] = short_of;
      }
      std::vector<std::string> all;
      std::istringstream words(d.extensions);
      for (std::string w; words >> w;) all.push_back(w);
      devices.push_back({{"index", d.index}, {"name", d.name}, {"vendor", d.vendor}, {"type", d.type},
                         {"version", d.version}, {"driver_version", d.driver_version},
                         {"opencl_c_version", d.opencl_c_version}, {"profile", d.profile},
                         {"compute_units", d.compute_units}, {"global_memory_bytes", d.global_memory},
                         {"max_parameter_size", d.max_parameter_size},
                         {"max_work_group_size", d.max_work_group_size}, {"extensions", ext},
                         {"all_extensions", all}, {"target_profiles", fits},
                         {"target_profiles_not_satisfied", misses}});
    }
    platforms.push_back({{"index", p.index}, {"name", p.name}, {"vendor", p.vendor},
                         {"version", p.version}, {"profile", p.profile}, {"devices", devices}});
  }
  json libraries = json::array();
  for (const OptionalLibrary& lib : f.libraries) {
    json l = {{"name", lib.name}, {"library", lib.library}, {"used_for", lib.used_for},
              {"found", lib.found}, {"path", lib.path}};
    if (is_emulation(lib)) l["emulation_built"] = lib.emulation_built;
    libraries.push_back(l);
  }
  json areas = json::array();
  for (const CacheAreaInfo& a : f.cache.areas)
    areas.push_back({{"name", a.name}, {"entries", a.entries}, {"bytes", a.bytes},
                     {"foreign_entries", a.foreign_entries}});
  return {{"gc2cl_version", gc2cl_version()},
          {"opencl", {{"loaded", f.cl.loaded}, {"reason", f.cl.why}, {"platforms", platforms}}},
          {"host_compiler", {{"command", f.compiler.command}, {"from_env", f.compiler.from_env},
                             {"found", f.compiler.found}, {"version", f.compiler.version}}},
          {"libraries", libraries},
          {"cache", {{"dir", f.cache.dir}, {"cap_bytes", f.cache.cap}, {"areas", areas}}}};
}

}  // namespace

CommandResult run_doctor(bool as_json, std::uint64_t cache_cap) {
  Findings f;
  f.cache = cache_info(cache_cap);
  CommandResult result;
  result.out = as_json ? json(f).dump(2) + "\n" : text(f);
  return result;
}

}  // namespace gc2cl
