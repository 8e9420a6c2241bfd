// Where an export keeps its sources. GPU Coder writes one flat folder; some projects split the
// same files into src/ and include/ below the export folder. Verify looks for entry points,
// project files and sources in each, and puts each on both builds' include paths.
#pragma once
#include <string>
#include <vector>

namespace gc2cl {

// "" (the export folder itself) first, then "include" and "src" where they hold sources or headers.
std::vector<std::string> source_folders(const std::string& export_dir);

// The folders of `source_folders`, as paths under `root` (root itself for "").
std::vector<std::string> source_folder_paths(const std::string& export_dir, const std::string& root);

}  // namespace gc2cl
