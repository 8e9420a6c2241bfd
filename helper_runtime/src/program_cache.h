// Programs and kernels: finding a translated TU's .cl (or precompiled NAME.pocl / NAME.clbin) along
// the search order of docs/contracts.md, building it with the runtime's options, caching the
// program per ProgramRef and the kernel object per (program, name), and saving built binaries.
#ifndef GC2CL_RUNTIME_PROGRAM_CACHE_H
#define GC2CL_RUNTIME_PROGRAM_CACHE_H

#include <CL/cl.h>

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "opencl_helper.h"
#include "runtime_config.h"

namespace gc2cl {

struct KernelEntry {
  cl_kernel kernel = nullptr;
  std::string name;
  cl_uint num_args = 0;
  // Runtime-owned device buffers by argument position, created on first use and grown if needed:
  // a packed struct's bytes, or the staged copy of a sub-array at a misaligned offset (launch.cc).
  std::vector<cl_mem> packed;
  std::vector<size_t> packed_size;
  // The kernel observes only its global index (its program's source says so, block_structure_scan.h;
  // no __local arguments, no required work-group size): a launch over sub-devices may narrow it.
  bool may_narrow = false;
};

// The folders searched for .cl and binary files, in order (for diagnostics and tests).
std::vector<std::string> kernel_search_dirs(const RuntimeConfig& config);

class ProgramCache {
 public:
  ProgramCache(cl_context context, std::vector<cl_device_id> devices, const RuntimeConfig& config,
               std::string platform_name);
  ~ProgramCache();
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;

  // The cached kernel; builds the program on first use. Fails with the code recorded (file not
  // found, build failure with its log, unknown kernel name with the names the program has).
  cudaError_t kernel(const ProgramRef& program, const char* name, KernelEntry** out);
  cudaError_t save_binary(const ProgramRef& program, const char* path);
  // The options programs are built with (defaults, -I folders but the .cl's own, user options).
  const std::string& base_options() const { return m_base_options; }
  // How the program was obtained: "source <path>", "embedded source", "binary <path>".
  std::string origin(const ProgramRef& program) const;

 private:
  struct Program {
    cl_program program = nullptr;
    std::string label;   // path or "embedded source"
    std::string origin;  // source / binary / embedded
    bool only_global_index = false;  // from the source; a binary's cannot be read
    std::unordered_map<std::string, std::unique_ptr<KernelEntry>> kernels;
  };
  struct FastKey {
    const char* file;
    const char* source;
    const char* kernel;
    bool operator==(const FastKey& o) const { return file == o.file && source == o.source && kernel == o.kernel; }
  };
  struct FastKeyHash {
    size_t operator()(const FastKey& k) const {
      size_t h = std::hash<const void*>()(k.file);
      h = h * 1000003u ^ std::hash<const void*>()(k.source);
      return h * 1000003u ^ std::hash<const void*>()(k.kernel);
    }
  };

  cudaError_t program(const ProgramRef& ref, Program** out);
  cudaError_t load(const ProgramRef& ref, Program* out);
  cudaError_t build(cl_program program, const std::string& options, const std::string& label);
  cudaError_t write_binary(cl_program program, const std::string& path);

  cl_context m_context;
  std::vector<cl_device_id> m_devices;
  RuntimeConfig m_config;
  std::string m_platform_name;
  std::string m_base_options;
  std::unordered_map<std::string, std::unique_ptr<Program>> m_programs;  // by file + source identity
  std::unordered_map<FastKey, KernelEntry*, FastKeyHash> m_fast;
};

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_PROGRAM_CACHE_H
