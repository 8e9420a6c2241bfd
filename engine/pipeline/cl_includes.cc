#include "pipeline/cl_includes.h"

#include <filesystem>
#include <set>

#include "file_bytes.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

constexpr int k_max_depth = 32;

struct Include {
  std::string name;
  bool quoted = false;
};

// The #include lines of `text`; false for one whose operand is neither "..." nor <...>.
bool includes_of(const std::string& text, std::vector<Include>* out) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::size_t p = text.find_first_not_of(" \t", pos);
    if (p < nl && text[p] == '#') {
      p = text.find_first_not_of(" \t", p + 1);
      if (p < nl && text.compare(p, 7, "include") == 0) {
        p = text.find_first_not_of(" \t", p + 7);
        if (p >= nl) return false;
        const char close = text[p] == '"' ? '"' : text[p] == '<' ? '>' : '\0';
        const std::size_t end = close ? text.find(close, p + 1) : std::string::npos;
        if (end == std::string::npos || end > nl) return false;
        out->push_back({text.substr(p + 1, end - p - 1), close == '"'});
      }
    }
    pos = nl + 1;
  }
  return true;
}

bool walk(const std::string& text, const std::string& own_dir, const std::vector<std::string>& dirs,
          int depth, std::set<std::string>* seen, std::string* key) {
  std::vector<Include> incs;
  if (!includes_of(text, &incs) || depth > k_max_depth) return false;
  for (const Include& inc : incs) {
    std::vector<std::string> candidates;
    if (fs::path(inc.name).is_absolute()) {
      candidates.push_back(inc.name);
    } else {
      if (inc.quoted && !own_dir.empty()) candidates.push_back(own_dir + "/" + inc.name);
      for (const std::string& d : dirs) candidates.push_back(d + "/" + inc.name);
    }
    std::string found;
    std::error_code ec;
    for (const std::string& c : candidates) {
      if (fs::is_regular_file(c, ec)) {
        found = fs::path(c).lexically_normal().string();
        break;
      }
    }
    *key += "include " + std::string(inc.quoted ? "\"" : "<") + inc.name + " from " + own_dir + ": ";
    if (found.empty()) {
      *key += "absent\n";
      continue;
    }
    *key += found + "\n";
    if (!seen->insert(found).second) continue;
    std::string bytes;
    if (!read_file(found, &bytes)) return false;
    *key += std::to_string(bytes.size()) + "\n" + bytes + "\n";
    if (!walk(bytes, fs::path(found).parent_path().string(), dirs, depth + 1, seen, key)) return false;
  }
  return true;
}

}  // namespace

bool append_cl_include_closure(const std::string& text, const std::vector<std::string>& include_dirs,
                               std::string* key) {
  std::set<std::string> seen;
  // The text itself is built from a file of the ICD's choosing: its own folder holds nothing.
  return walk(text, "", include_dirs, 0, &seen, key);
}

}  // namespace gc2cl
