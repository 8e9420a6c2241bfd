#include "verify/export_layout.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace gc2cl {

namespace {
bool holds_sources(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string ext = it->path().extension().string();
    if (it->is_regular_file(ec) &&
        (ext == ".h" || ext == ".hpp" || ext == ".cu" || ext == ".cuh" || ext == ".cpp" || ext == ".c")) {
      return true;
    }
  }
  return false;
}
}  // namespace

std::vector<std::string> source_folders(const std::string& export_dir) {
  std::vector<std::string> out = {""};
  for (const char* sub : {"include", "src"}) {
    if (holds_sources(fs::path(export_dir) / sub)) out.push_back(sub);
  }
  return out;
}

std::vector<std::string> source_folder_paths(const std::string& export_dir, const std::string& root) {
  std::vector<std::string> out;
  for (const std::string& f : source_folders(export_dir)) {
    out.push_back(f.empty() ? root : (fs::path(root) / f).string());
  }
  return out;
}

}  // namespace gc2cl
