#include "pipeline/opencl_library.h"

#include <dlfcn.h>

namespace gc2cl {
namespace {

template <typename F>
bool resolve(void* lib, const char* name, F* f) {
  *f = reinterpret_cast<F>(dlsym(lib, name));
  return *f != nullptr;
}

struct Loaded {
  OpenClLibrary api;
  bool ok = false;
  std::string why;
};

Loaded load() {
  Loaded l;
  void* lib = dlopen("libOpenCL.so.1", RTLD_NOW | RTLD_LOCAL);
  if (lib == nullptr) lib = dlopen("libOpenCL.so", RTLD_NOW | RTLD_LOCAL);
  if (lib == nullptr) {
    l.why = "libOpenCL.so.1 not found";
    return l;
  }
  OpenClLibrary& a = l.api;
  l.ok = resolve(lib, "clGetPlatformIDs", &a.get_platforms) &&
         resolve(lib, "clGetDeviceIDs", &a.get_devices) &&
         resolve(lib, "clGetDeviceInfo", &a.device_info) &&
         resolve(lib, "clGetPlatformInfo", &a.platform_info) &&
         resolve(lib, "clCreateContext", &a.create_context) &&
         resolve(lib, "clReleaseContext", &a.release_context) &&
         resolve(lib, "clCreateProgramWithSource", &a.create_program) &&
         resolve(lib, "clBuildProgram", &a.build_program) &&
         resolve(lib, "clGetProgramBuildInfo", &a.build_info) &&
         resolve(lib, "clReleaseProgram", &a.release_program);
  if (!l.ok) l.why = "libOpenCL.so.1 lacks OpenCL 1.2 entry points";
  return l;
}

}  // namespace

const OpenClLibrary* opencl_library(std::string* why) {
  static const Loaded loaded = load();
  if (!loaded.ok) {
    if (why != nullptr) *why = loaded.why;
    return nullptr;
  }
  return &loaded.api;
}

}  // namespace gc2cl
