// Which kernels may have written an entry point's output, so a mismatch points somewhere: the
// kernels launched with a device buffer of that output's name (`gpu_NAME` or `NAME`) as an
// argument whose parameter is not const, found by the structure scan of the export's CUDA TUs.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace gc2cl {

struct KernelRef {
  std::string name;
  std::string file;
  int line = 0;
};

// output name -> kernels (sorted, unique by name), for every non-const kernel argument of the export.
std::map<std::string, std::vector<KernelRef>> output_writers(const std::string& export_dir);

// The kernels for one output: by its name, then without a "_data" suffix, then with one (the
// elements of an emxArray output live in gpu_NAME_data).
std::vector<KernelRef> writers_of(const std::map<std::string, std::vector<KernelRef>>& writers,
                                  const std::string& output);

}  // namespace gc2cl
