#include "file_bytes.h"

#include <fstream>
#include <sstream>

namespace gc2cl {

bool read_file(const std::string& path, std::string* bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return false;
  *bytes = ss.str();
  return true;
}

}  // namespace gc2cl
