#include "program_cache.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

#include "block_structure_scan.h"
#include "cl_errors.h"
#include "error_state.h"

namespace gc2cl {
namespace {

cudaError_t cl_fail(const std::string& what, cl_int err) { return fail(cuda_error_from_cl(err), cl_failure(what, err)); }

std::mutex& registered_mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::string>& registered_dirs() {
  static std::vector<std::string> dirs;
  return dirs;
}

std::string executable_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string path(buf, static_cast<size_t>(n));
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::string join(const std::string& dir, const std::string& file) {
  if (dir.empty()) return file;
  return dir.back() == '/' ? dir + file : dir + "/" + file;
}

std::string dir_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

bool read_file(const std::string& path, std::string* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::ostringstream ss;
  ss << f.rdbuf();
  *out = ss.str();
  return true;
}

std::string strip_cl(const std::string& file) {
  return file.size() > 3 && file.compare(file.size() - 3, 3, ".cl") == 0 ? file.substr(0, file.size() - 3) : file;
}

std::string build_log(cl_program program, const std::vector<cl_device_id>& devices) {
  std::string log;
  for (cl_device_id d : devices) {
    size_t n = 0;
    if (clGetProgramBuildInfo(program, d, CL_PROGRAM_BUILD_LOG, 0, nullptr, &n) != CL_SUCCESS || n <= 1) continue;
    std::string s(n, '\0');
    clGetProgramBuildInfo(program, d, CL_PROGRAM_BUILD_LOG, n, &s[0], nullptr);
    s.resize(n - 1);
    log += s;
    break;  // sub-devices of one device give the same log
  }
  return log;
}

}  // namespace

void add_kernel_search_dir(const char* dir) {
  if (!dir || !*dir) return;
  std::lock_guard<std::mutex> lock(registered_mutex());
  for (const std::string& d : registered_dirs())
    if (d == dir) return;
  registered_dirs().push_back(dir);
}

std::vector<std::string> kernel_search_dirs(const RuntimeConfig& config) {
  std::vector<std::string> dirs;
  if (!config.kernel_dir.empty()) dirs.push_back(config.kernel_dir);
  const std::string exe = executable_dir();
  if (!exe.empty()) dirs.push_back(exe);
#ifdef GC2CL_KERNEL_BUILD_DIR
  dirs.push_back(GC2CL_KERNEL_BUILD_DIR);
#endif
  {
    std::lock_guard<std::mutex> lock(registered_mutex());
    for (const std::string& d : registered_dirs()) dirs.push_back(d);
  }
  dirs.push_back(".");
  return dirs;
}

ProgramCache::ProgramCache(cl_context context, std::vector<cl_device_id> devices, const RuntimeConfig& config,
                           std::string platform_name)
    : m_context(context), m_devices(std::move(devices)), m_config(config), m_platform_name(std::move(platform_name)) {
  m_base_options = "-cl-std=CL1.2 -I" GC2CL_DEVICE_INCLUDE_DIR " -DGC2CL_CLUSTERS=" +
                   std::to_string(m_devices.size());
}

ProgramCache::~ProgramCache() {
  for (auto& p : m_programs) {
    for (auto& k : p.second->kernels) {
      for (cl_mem m : k.second->packed)
        if (m) clReleaseMemObject(m);
      if (k.second->kernel) clReleaseKernel(k.second->kernel);
    }
    if (p.second->program) clReleaseProgram(p.second->program);
  }
}

cudaError_t ProgramCache::build(cl_program program, const std::string& options, const std::string& label) {
  const cl_int err = clBuildProgram(program, static_cast<cl_uint>(m_devices.size()), m_devices.data(),
                                    options.c_str(), nullptr, nullptr);
  if (err == CL_SUCCESS) return cudaSuccess;
  std::string detail = cl_failure("building " + label + " with options '" + options + "': clBuildProgram", err);
  const std::string log = build_log(program, m_devices);
  if (!log.empty()) detail += "\nbuild log:\n" + log;
  return fail(err == CL_BUILD_PROGRAM_FAILURE ? cudaErrorInvalidSource : cuda_error_from_cl(err), detail);
}

cudaError_t ProgramCache::write_binary(cl_program program, const std::string& path) {
  cl_uint n = 0;
  cl_int err = clGetProgramInfo(program, CL_PROGRAM_NUM_DEVICES, sizeof n, &n, nullptr);
  if (err != CL_SUCCESS || n == 0) return cl_fail("clGetProgramInfo(CL_PROGRAM_NUM_DEVICES)", err);
  std::vector<size_t> sizes(n);
  err = clGetProgramInfo(program, CL_PROGRAM_BINARY_SIZES, n * sizeof(size_t), sizes.data(), nullptr);
  if (err != CL_SUCCESS) return cl_fail("clGetProgramInfo(CL_PROGRAM_BINARY_SIZES)", err);
  std::vector<std::vector<unsigned char>> bins(n);
  std::vector<unsigned char*> ptrs(n);
  for (cl_uint i = 0; i < n; ++i) {
    bins[i].resize(sizes[i]);
    ptrs[i] = bins[i].data();
  }
  err = clGetProgramInfo(program, CL_PROGRAM_BINARIES, n * sizeof(unsigned char*), ptrs.data(), nullptr);
  if (err != CL_SUCCESS) return cl_fail("clGetProgramInfo(CL_PROGRAM_BINARIES)", err);
  if (bins[0].empty()) return fail(cudaErrorNotSupported, "the implementation returned an empty program binary");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return fail(cudaErrorInvalidValue, "cannot write program binary '" + path + "'");
  const bool ok = std::fwrite(bins[0].data(), 1, bins[0].size(), f) == bins[0].size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) return fail(cudaErrorUnknown, "short write of program binary '" + path + "'");
  return cudaSuccess;
}

cudaError_t ProgramCache::load(const ProgramRef& ref, Program* out) {
  const std::string file = ref.cl_file ? ref.cl_file : "";
  std::vector<std::string> dirs;
  if (!file.empty() && file[0] == '/') {
    dirs.push_back("");
  } else {
    dirs = kernel_search_dirs(m_config);
  }
  const std::string stem = strip_cl(file);
  std::string tried;
  cl_int err = CL_SUCCESS;

  if (m_config.program_binary && !file.empty()) {
    for (const std::string& dir : dirs) {
      for (const char* ext : {".pocl", ".clbin"}) {
        const std::string path = join(dir, stem + ext);
        std::string bytes;
        if (!read_file(path, &bytes)) continue;
        std::vector<size_t> sizes(m_devices.size(), bytes.size());
        std::vector<const unsigned char*> ptrs(m_devices.size(), reinterpret_cast<const unsigned char*>(bytes.data()));
        std::vector<cl_int> status(m_devices.size(), CL_SUCCESS);
        cl_program p = clCreateProgramWithBinary(m_context, static_cast<cl_uint>(m_devices.size()), m_devices.data(),
                                                 sizes.data(), ptrs.data(), status.data(), &err);
        if (!p) return cl_fail("loading program binary " + path + ": clCreateProgramWithBinary", err);
        const cudaError_t e = build(p, m_base_options + " -I" + dir_of(path) +
                                           (m_config.extra_build_options.empty() ? "" : " " + m_config.extra_build_options),
                                    "binary " + path);
        if (e != cudaSuccess) {
          clReleaseProgram(p);
          return e;
        }
        out->program = p;
        out->label = path;
        out->origin = "binary " + path;
        return cudaSuccess;
      }
    }
  }

  std::string source;
  std::string found;
  if (ref.embedded_source) {
    source = ref.embedded_source;
    out->label = file.empty() ? "embedded source" : "embedded source of " + file;
    out->origin = "embedded source";
  } else {
    if (file.empty()) return fail(cudaErrorInvalidValue, "ProgramRef has neither a .cl file nor embedded source");
    for (const std::string& dir : dirs) {
      const std::string path = join(dir, file);
      if (read_file(path, &source)) {
        found = path;
        break;
      }
      tried += (tried.empty() ? "" : ", ") + path;
    }
    if (found.empty()) {
      return fail(cudaErrorFileNotFound, "kernel source '" + file + "' not found (looked at: " + tried +
                                             "; set GC2CL_KERNEL_DIR)");
    }
    out->label = found;
    out->origin = "source " + found;
  }
  out->only_global_index = observes_only_global_index(source);
  const char* text = source.c_str();
  const size_t length = source.size();
  cl_program p = clCreateProgramWithSource(m_context, 1, &text, &length, &err);
  if (!p) return cl_fail("clCreateProgramWithSource(" + out->label + ")", err);
  std::string options = m_base_options;
  if (!found.empty()) options += " -I" + dir_of(found);
  if (!m_config.extra_build_options.empty()) options += " " + m_config.extra_build_options;
  const cudaError_t e = build(p, options, out->label);
  if (e != cudaSuccess) {
    clReleaseProgram(p);
    return e;
  }
  out->program = p;
  if (m_config.save_binary && !file.empty()) {
    const std::string dir = !m_config.kernel_dir.empty() ? m_config.kernel_dir : (found.empty() ? "." : dir_of(found));
    const bool pocl = m_platform_name.find("Portable Computing Language") != std::string::npos;
    const std::string path = join(dir, stem.substr(stem.rfind('/') == std::string::npos ? 0 : stem.rfind('/') + 1) +
                                           (pocl ? ".pocl" : ".clbin"));
    if (write_binary(p, path) != cudaSuccess) {
      std::fprintf(stderr, "gc2cl: GC2CL_SAVE_BINARY: %s\n", last_error_detail());
      take_last_error();  // a failed convenience save is not the program's error
    }
  }
  return cudaSuccess;
}

cudaError_t ProgramCache::program(const ProgramRef& ref, Program** out) {
  // Identity: the file name, plus the embedded text's address (one translated TU, one ProgramRef).
  char addr[32];
  std::snprintf(addr, sizeof addr, "%p", static_cast<const void*>(ref.embedded_source));
  const std::string key = std::string(ref.cl_file ? ref.cl_file : "") + '\n' + addr;
  auto it = m_programs.find(key);
  if (it != m_programs.end()) {
    *out = it->second.get();
    return cudaSuccess;
  }
  auto p = std::make_unique<Program>();
  const cudaError_t e = load(ref, p.get());
  if (e != cudaSuccess) return e;  // not cached: a later launch retries (after a fix of the file)
  *out = p.get();
  m_programs.emplace(key, std::move(p));
  return cudaSuccess;
}

cudaError_t ProgramCache::kernel(const ProgramRef& ref, const char* name, KernelEntry** out) {
  const FastKey fast{ref.cl_file, ref.embedded_source, name};
  auto hit = m_fast.find(fast);
  if (hit != m_fast.end()) {
    *out = hit->second;
    return cudaSuccess;
  }
  if (!name) return fail(cudaErrorInvalidDeviceFunction, "kernel name is null");
  Program* p = nullptr;
  const cudaError_t e = program(ref, &p);
  if (e != cudaSuccess) return e;
  auto k = p->kernels.find(name);
  if (k == p->kernels.end()) {
    cl_int err = CL_SUCCESS;
    cl_kernel kernel = clCreateKernel(p->program, name, &err);
    if (!kernel) {
      size_t n = 0;
      std::string names;
      if (clGetProgramInfo(p->program, CL_PROGRAM_KERNEL_NAMES, 0, nullptr, &n) == CL_SUCCESS && n > 1) {
        names.resize(n);
        clGetProgramInfo(p->program, CL_PROGRAM_KERNEL_NAMES, n, &names[0], nullptr);
        names.resize(n - 1);
      }
      return fail(err == CL_INVALID_KERNEL_NAME ? cudaErrorInvalidDeviceFunction : cuda_error_from_cl(err),
                  cl_failure(std::string("kernel '") + name + "' in " + p->label + ": clCreateKernel", err) +
                      " (kernels: " + names + ")");
    }
    auto entry = std::make_unique<KernelEntry>();
    entry->kernel = kernel;
    entry->name = name;
    clGetKernelInfo(kernel, CL_KERNEL_NUM_ARGS, sizeof entry->num_args, &entry->num_args, nullptr);
    entry->packed.assign(entry->num_args, nullptr);
    entry->packed_size.assign(entry->num_args, 0);
    if (p->only_global_index) {
      cl_ulong local_bytes = 0;
      size_t required[3] = {0, 0, 0};
      entry->may_narrow =
          clGetKernelWorkGroupInfo(kernel, m_devices[0], CL_KERNEL_LOCAL_MEM_SIZE, sizeof local_bytes, &local_bytes,
                                   nullptr) == CL_SUCCESS &&
          local_bytes == 0 &&
          clGetKernelWorkGroupInfo(kernel, m_devices[0], CL_KERNEL_COMPILE_WORK_GROUP_SIZE, sizeof required, required,
                                   nullptr) == CL_SUCCESS &&
          required[0] == 0;
    }
    k = p->kernels.emplace(name, std::move(entry)).first;
  }
  m_fast.emplace(fast, k->second.get());
  *out = k->second.get();
  return cudaSuccess;
}

cudaError_t ProgramCache::save_binary(const ProgramRef& ref, const char* path) {
  if (!path || !*path) return fail(cudaErrorInvalidValue, "save_program_binary: no path");
  Program* p = nullptr;
  const cudaError_t e = program(ref, &p);
  if (e != cudaSuccess) return e;
  return write_binary(p->program, path);
}

std::string ProgramCache::origin(const ProgramRef& ref) const {
  char addr[32];
  std::snprintf(addr, sizeof addr, "%p", static_cast<const void*>(ref.embedded_source));
  auto it = m_programs.find(std::string(ref.cl_file ? ref.cl_file : "") + '\n' + addr);
  return it == m_programs.end() ? "" : it->second->origin;
}

}  // namespace gc2cl
