#include "verify/kernel_coverage.h"

#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "file_bytes.h"

namespace gc2cl {

KernelCatalog read_kernel_catalog(const std::string& report_path) {
  KernelCatalog catalog;
  std::string text;
  if (!read_file(report_path, &text)) return catalog;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || !j.contains("kernels") || !j["kernels"].is_array()) return catalog;
  for (const auto& k : j["kernels"]) {
    if (!k.contains("cuda_name") || !k["cuda_name"].is_string()) continue;
    const std::string cuda = k["cuda_name"].get<std::string>();
    catalog.cuda_names.insert(cuda);
    if (k.contains("name") && k["name"].is_string()) catalog.cuda_name_of[k["name"].get<std::string>()] = cuda;
    if (k.contains("status") && k["status"].is_string()) catalog.status_of[cuda] = k["status"].get<std::string>();
  }
  return catalog;
}

LaunchLog read_launch_log(const std::string& path, const KernelCatalog& catalog) {
  LaunchLog log;
  std::string text;
  if (!read_file(path, &text)) return log;
  std::set<std::string> launched;
  std::istringstream lines(text);
  std::string name;
  while (std::getline(lines, name)) {
    if (name.empty()) continue;
    log.last = name;
    const auto renamed = catalog.cuda_name_of.find(name);
    const std::string cuda = renamed != catalog.cuda_name_of.end() ? renamed->second : name;
    if (catalog.cuda_names.count(cuda) != 0) launched.insert(cuda);
  }
  const auto renamed = catalog.cuda_name_of.find(log.last);
  if (renamed != catalog.cuda_name_of.end()) log.last = renamed->second;
  log.kernels.assign(launched.begin(), launched.end());
  return log;
}

namespace {
std::string names(const std::vector<std::string>& list) {
  std::string s;
  for (std::size_t i = 0; i < list.size() && i < 8; ++i) s += (i ? ", " : "") + list[i];
  if (list.size() > 8) s += " and " + std::to_string(list.size() - 8) + " more";
  return s;
}
}  // namespace

std::string launch_difference(const LaunchLog& reference, const LaunchLog& translated) {
  std::vector<std::string> only_reference, only_translated;
  std::set_difference(reference.kernels.begin(), reference.kernels.end(), translated.kernels.begin(),
                      translated.kernels.end(), std::back_inserter(only_reference));
  std::set_difference(translated.kernels.begin(), translated.kernels.end(), reference.kernels.begin(),
                      reference.kernels.end(), std::back_inserter(only_translated));
  std::string s;
  if (!only_reference.empty()) s += "the reference launched " + names(only_reference) + ", the translation did not";
  if (!only_translated.empty()) {
    s += std::string(s.empty() ? "" : "; ") + "the translation launched " + names(only_translated) +
         ", the reference did not";
  }
  return s.empty() ? s : "kernel coverage differs: " + s;
}

}  // namespace gc2cl
