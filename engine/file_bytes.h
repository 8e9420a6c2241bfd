// Reading a whole file as bytes: the one way the engine loads sources, rules and reports.
#pragma once
#include <string>

namespace gc2cl {

// The file's bytes, unchanged (binary mode). False when it cannot be opened or a read fails.
bool read_file(const std::string& path, std::string* bytes);

}  // namespace gc2cl
