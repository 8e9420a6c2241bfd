#include "block_structure_scan.h"

#include <cctype>
#include <cstring>

namespace gc2cl {
namespace {

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

bool starts_with(const std::string& s, const char* prefix) { return s.compare(0, std::strlen(prefix), prefix) == 0; }

// Names that let a kernel see which work-items share a work-group, or make them cooperate.
bool exposes_block_structure(const std::string& name) {
  static const char* const exact[] = {
      "barrier", "mem_fence", "read_mem_fence", "write_mem_fence", "local", "__local", "get_num_groups",
      "gc2cl_group_id", "gc2cl_num_groups", "gc2cl_chunk_index", "gc2cl_chunk_code", "gc2cl_linear_block_index",
      "mwGetThreadIndexWithinBlock", "mwGetBlockIndex", "mwGetThreadsPerBlock", "mwGetBlocksPerGrid",
      "mwIsLastBlock", "gc2cl_ballot", "gc2cl_activemask", "gc2cl_any", "gc2cl_all", "async_work_group_copy",
      "async_work_group_strided_copy", "wait_group_events"};
  for (const char* e : exact)
    if (name == e) return true;
  static const char* const prefixes[] = {"get_local_", "get_group_", "get_enqueued_", "work_group_", "sub_group_",
                                         "gc2cl_shfl"};
  for (const char* p : prefixes)
    if (starts_with(name, p)) return true;
  return false;
}

}  // namespace

bool observes_only_global_index(const std::string& source, std::string* reason) {
  const size_t n = source.size();
  size_t i = 0;
  bool line_start = true;
  while (i < n) {
    const char c = source[i];
    if (c == '/' && i + 1 < n && source[i + 1] == '/') {
      while (i < n && source[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && source[i + 1] == '*') {
      const size_t end = source.find("*/", i + 2);
      i = end == std::string::npos ? n : end + 2;
      continue;
    }
    if (c == '"' || c == '\'') {
      for (++i; i < n && source[i] != c; ++i)
        if (source[i] == '\\') ++i;
      ++i;
      continue;
    }
    if (c == '\n') {
      line_start = true;
      ++i;
      continue;
    }
    if (line_start && c == '#') {
      const size_t end = source.find('\n', i);
      const std::string line = source.substr(i, end == std::string::npos ? std::string::npos : end - i);
      size_t k = 1;
      while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
      if (line.compare(k, 7, "include") == 0 && line.find("gc2cl_device.h") == std::string::npos) {
        if (reason) *reason = line;
        return false;
      }
      // Other directives (#define, #pragma) may still name a helper: scan them as code.
    }
    if (!std::isspace(static_cast<unsigned char>(c))) line_start = false;
    if (ident_char(c) && !std::isdigit(static_cast<unsigned char>(c))) {
      const size_t start = i;
      while (i < n && ident_char(source[i])) ++i;
      const std::string name = source.substr(start, i - start);
      if (exposes_block_structure(name)) {
        if (reason) *reason = name;
        return false;
      }
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      while (i < n && ident_char(source[i])) ++i;  // 1.0e5f, 0x1F: not names
      continue;
    }
    ++i;
  }
  return true;
}

}  // namespace gc2cl
