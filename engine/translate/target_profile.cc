// Loads rulesets/targets/*.yaml into a TargetProfile. Every error is a Diagnostic naming file:line
// of the offending key (or of a quoted string left open).
#include "target_profile.h"

#include <yaml-cpp/yaml.h>

#include <set>

#include "file_bytes.h"
#include "rules/runaway_quote_yaml.h"

namespace gc2cl {
namespace {

constexpr const char* k_code = "GC2CL-E030";
constexpr const char* k_rule = "target-profile";

Diagnostic error_at(const std::string& path, const YAML::Mark& mark, const std::string& message,
                    const std::string& hint = "") {
  Diagnostic d;
  d.code = k_code;
  d.severity = Severity::Error;
  d.file = path;
  d.line = mark.line >= 0 ? mark.line + 1 : 0;
  d.col = mark.column >= 0 ? mark.column + 1 : 0;
  d.rule = k_rule;
  d.message = message;
  d.hint = hint;
  return d;
}

bool read_int(const std::string& path, const YAML::Node& key, const YAML::Node& value, int* out,
              std::vector<Diagnostic>* errors) {
  try {
    const long long v = value.as<long long>();
    if (v < 0 || v > 1 << 30) throw YAML::Exception(value.Mark(), "out of range");
    *out = static_cast<int>(v);
    return true;
  } catch (const YAML::Exception&) {
    errors->push_back(error_at(path, value.Mark(),
                               "'" + key.as<std::string>() + "' must be a non-negative integer",
                               "0 means unlimited"));
    return false;
  }
}

bool read_bool(const std::string& path, const YAML::Node& key, const YAML::Node& value, bool* out,
               std::vector<Diagnostic>* errors) {
  try {
    *out = value.as<bool>();
    return true;
  } catch (const YAML::Exception&) {
    errors->push_back(error_at(path, value.Mark(),
                               "'" + key.as<std::string>() + "' must be true or false"));
    return false;
  }
}

bool read_string(const std::string& path, const YAML::Node& key, const YAML::Node& value,
                 std::string* out, std::vector<Diagnostic>* errors) {
  if (!value.IsScalar()) {
    errors->push_back(error_at(path, value.Mark(),
                               "'" + key.as<std::string>() + "' must be a string"));
    return false;
  }
  *out = value.as<std::string>();
  return true;
}

void parse(const std::string& path, const YAML::Node& root, TargetLoadResult* result) {
  auto& errors = result->errors;
  TargetProfile& p = result->profile;
  if (!root.IsMap()) {
    errors.push_back(error_at(path, root.Mark(), "a target profile must be a YAML mapping"));
    return;
  }
  bool has_name = false;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;  // a copy: it->second is a temporary
    const std::string k = key.as<std::string>();
    if (k == "name") {
      has_name = read_string(path, key, value, &p.name, &errors);
    } else if (k == "description") {
      read_string(path, key, value, &p.description, &errors);
    } else if (k == "packing") {
      std::string v;
      if (!read_string(path, key, value, &v, &errors)) continue;
      if (v == "never") p.packing = PackingPolicy::Never;
      else if (v == "over_limit") p.packing = PackingPolicy::OverLimit;
      else if (v == "always") p.packing = PackingPolicy::Always;
      else
        errors.push_back(error_at(path, value.Mark(), "unknown packing policy '" + v + "'",
                                  "use never, over_limit or always"));
    } else if (k == "max_kernel_args") {
      read_int(path, key, value, &p.max_kernel_args, &errors);
    } else if (k == "max_parameter_size") {
      read_int(path, key, value, &p.max_parameter_size, &errors);
    } else if (k == "max_work_group_size") {
      read_int(path, key, value, &p.max_work_group_size, &errors);
    } else if (k == "fp64") {
      read_bool(path, key, value, &p.fp64, &errors);
    } else if (k == "int64") {
      read_bool(path, key, value, &p.int64, &errors);
    } else if (k == "fp_contract") {
      read_bool(path, key, value, &p.fp_contract, &errors);
    } else if (k == "embedded_profile") {
      read_bool(path, key, value, &p.embedded_profile, &errors);
    } else if (k == "opencl_c_version") {
      if (read_string(path, key, value, &p.opencl_c_version, &errors) &&
          p.opencl_c_version != "1.2" && p.opencl_c_version != "2.0" &&
          p.opencl_c_version != "3.0")
        errors.push_back(error_at(path, value.Mark(),
                                  "unknown OpenCL C version '" + p.opencl_c_version + "'",
                                  "use 1.2, 2.0 or 3.0"));
    } else if (k == "build_options") {
      if (!value.IsSequence()) {
        errors.push_back(error_at(path, value.Mark(), "'build_options' must be a list of strings"));
        continue;
      }
      for (const auto& item : value) {
        std::string s;
        if (read_string(path, key, item, &s, &errors)) p.build_options.push_back(s);
      }
    } else if (k == "build_system") {
      if (read_string(path, key, value, &p.build_system, &errors) &&
          p.build_system != "cmake" && p.build_system != "kalray-make")
        errors.push_back(error_at(path, value.Mark(),
                                  "unknown build system '" + p.build_system + "'",
                                  "use cmake or kalray-make"));
    } else {
      errors.push_back(error_at(path, key.Mark(), "unknown key '" + k + "' in target profile",
                                "known keys: name, description, packing, max_kernel_args, "
                                "max_parameter_size, max_work_group_size, fp64, int64, "
                                "fp_contract, embedded_profile, opencl_c_version, "
                                "build_options, build_system"));
    }
  }
  if (!has_name && errors.empty())
    errors.push_back(error_at(path, root.Mark(), "target profile has no 'name'"));
  if (p.build_system.empty()) p.build_system = "cmake";
}

}  // namespace

TargetLoadResult load_target_profile(const std::string& path) {
  TargetLoadResult result;
  std::string text;
  if (!read_file(path, &text)) {
    Diagnostic d;
    d.code = k_code;
    d.file = path;
    d.rule = k_rule;
    d.message = "cannot read target profile";
    result.errors.push_back(d);
    result.ok = false;
    return result;
  }
  try {
    const YAML::Node root = YAML::Load(text);
    if (const auto open = runaway_quote_below(text, root)) {
      result.errors.push_back(error_at(path, open->mark, open->message, open->hint));
    } else {
      parse(path, root, &result);
    }
  } catch (const YAML::Exception& e) {
    result.errors.push_back(error_at(path, e.mark, "invalid YAML: " + e.msg));
  }
  result.ok = result.errors.empty();
  return result;
}

}  // namespace gc2cl
