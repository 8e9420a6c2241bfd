// SARIF writer. Only the properties a viewer needs are written; every string goes through
// nlohmann-json, so escaping is exact. Object keys are sorted (nlohmann::json), which keeps the
// output byte-identical between runs.
#include "review/sarif.h"

#include <map>
#include <set>

#include <nlohmann/json.hpp>

namespace gc2cl {
namespace {

using nlohmann::json;

const char* sarif_level(Severity severity) {
  switch (severity) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

// Percent-encodes a relative path for a URI reference, keeping '/' and the unreserved set.
std::string uri_path(const std::string& path) {
  static const char k_hex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    if (keep) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += k_hex[c >> 4];
      out += k_hex[c & 0xF];
    }
  }
  return out;
}

// nlohmann::json refuses invalid UTF-8 when dumping; diagnostics quote source bytes, so replace
// what is not UTF-8 with U+FFFD first.
std::string valid_utf8(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    unsigned char c = b(i);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = n != 0 && i + n <= s.size();
    for (std::size_t k = 1; ok && k < n; ++k) ok = (b(i + k) & 0xC0) == 0x80;
    if (ok && n == 2) ok = c >= 0xC2;
    if (ok && n == 3) ok = !(c == 0xE0 && b(i + 1) < 0xA0) && !(c == 0xED && b(i + 1) >= 0xA0);
    if (ok && n == 4) ok = !(c == 0xF0 && b(i + 1) < 0x90) && !(c > 0xF4 || (c == 0xF4 && b(i + 1) >= 0x90));
    if (!ok) {
      out += "\xEF\xBF\xBD";
      ++i;
      continue;
    }
    out.append(s, i, n);
    i += n;
  }
  return out;
}

std::string rule_id_of(const Diagnostic& d) { return d.rule.empty() ? d.code : d.rule; }

}  // namespace

std::string directory_uri(const std::string& absolute_dir) {
  std::string path = absolute_dir;
  if (path.empty() || path.back() != '/') path += '/';
  return "file://" + uri_path(path);
}

std::string to_sarif(const std::vector<Diagnostic>& diagnostics, const SarifTool& tool,
                     const std::vector<SarifRule>& rules, const SarifOptions& options) {
  std::map<std::string, const SarifRule*> described;
  for (const SarifRule& r : rules) described.emplace(r.id, &r);

  // Rules referenced by results, sorted by id, each with the first code seen for it.
  std::map<std::string, std::string> used;  // id -> code
  for (const Diagnostic& d : diagnostics) used.emplace(rule_id_of(d), d.code);
  std::map<std::string, std::size_t> rule_index;
  json rule_list = json::array();
  for (const auto& [id, code] : used) {
    json descriptor = {{"id", valid_utf8(id)}};
    if (!code.empty() && code != id) descriptor["name"] = valid_utf8(code);
    auto it = described.find(id);
    if (it != described.end()) {
      if (!it->second->description.empty()) {
        descriptor["shortDescription"] = {{"text", valid_utf8(it->second->description)}};
      }
      if (!it->second->help.empty()) descriptor["help"] = {{"text", valid_utf8(it->second->help)}};
    }
    rule_index[id] = rule_list.size();
    rule_list.push_back(descriptor);
  }

  json results = json::array();
  for (const Diagnostic& d : diagnostics) {
    std::string text = d.message.empty() ? d.code : d.message;
    if (!d.hint.empty()) text += "\nhint: " + d.hint;
    json result = {{"ruleId", valid_utf8(rule_id_of(d))},
                   {"ruleIndex", rule_index[rule_id_of(d)]},
                   {"level", sarif_level(d.severity)},
                   {"message", {{"text", valid_utf8(text)}}}};
    if (!d.code.empty()) result["properties"] = {{"code", valid_utf8(d.code)}};
    if (!d.file.empty()) {
      json artifact = {{"uri", uri_path(d.file)}};
      if (!options.source_root_uri.empty()) artifact["uriBaseId"] = "SRCROOT";
      json physical = {{"artifactLocation", artifact}};
      if (d.line > 0) {
        json region = {{"startLine", d.line}};
        if (d.col > 0) region["startColumn"] = d.col;
        physical["region"] = region;
      }
      result["locations"] = json::array({{{"physicalLocation", physical}}});
    }
    results.push_back(result);
  }

  json driver = {{"name", valid_utf8(tool.name)}, {"rules", rule_list}};
  if (!tool.version.empty()) driver["version"] = valid_utf8(tool.version);
  if (!tool.information_uri.empty()) driver["informationUri"] = valid_utf8(tool.information_uri);
  json run = {{"tool", {{"driver", driver}}}, {"results", results}, {"columnKind", "unicodeCodePoints"}};
  if (!options.source_root_uri.empty()) {
    run["originalUriBaseIds"] = {{"SRCROOT", {{"uri", options.source_root_uri}}}};
  }
  json log = {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
              {"version", "2.1.0"},
              {"runs", json::array({run})}};
  return log.dump(2) + "\n";
}

}  // namespace gc2cl
