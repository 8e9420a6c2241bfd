// isolate_unbuildable_kernels against a real OpenCL compiler: a .cl where one kernel uses CUDA's
// float atomicAdd (translated to atomic_add, which OpenCL 1.2 has only for integers) keeps its
// good kernel and loses the bad one. Exit 77 without an OpenCL platform.
#define CL_TARGET_OPENCL_VERSION 120
#include <CL/cl.h>

#include <iostream>

#include "translate/build_isolation.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  cl_platform_id platform = nullptr;
  cl_uint n = 0;
  if (clGetPlatformIDs(1, &platform, &n) != CL_SUCCESS || n == 0) {
    std::cout << "no OpenCL platform: skipped\n";
    return 77;
  }
  cl_device_id device = nullptr;
  if (clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 1, &device, nullptr) != CL_SUCCESS) return 77;
  cl_int err = CL_SUCCESS;
  cl_context ctx = clCreateContext(nullptr, 1, &device, nullptr, nullptr, &err);
  const std::string options = std::string("-cl-std=CL1.2 -I ") + argv[1];
  const gc2cl::ClBuilder build = [&](const std::string& text, std::string* log) {
    const char* src = text.c_str();
    cl_program p = clCreateProgramWithSource(ctx, 1, &src, nullptr, &err);
    const bool ok = clBuildProgram(p, 1, &device, options.c_str(), nullptr, nullptr) == CL_SUCCESS;
    if (!ok) {
      size_t size = 0;
      clGetProgramBuildInfo(p, device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &size);
      log->assign(size, '\0');
      clGetProgramBuildInfo(p, device, CL_PROGRAM_BUILD_LOG, size, log->data(), nullptr);
    }
    clReleaseProgram(p);
    return ok;
  };
  const std::string cl =
      "#include \"gc2cl_device.h\"\n"
      "__kernel void good(__global int32_T *count)\n{\n  atomic_add(&count[0], 1);\n}\n"
      "__kernel void bad(__global real32_T *total)\n{\n  atomic_add(&total[0], 1.0F);\n}\n";
  std::vector<gc2cl::KernelRecord> kernels(2);
  kernels[0].name = "good";
  kernels[0].status = "translated";
  kernels[1].name = "bad";
  kernels[1].status = "translated";
  const gc2cl::IsolationResult r = gc2cl::isolate_unbuildable_kernels(cl, build, &kernels);
  std::cout << "built " << r.built << ", failing " << r.failing.size() << ": "
            << (r.failing.empty() ? "" : r.failing[0]) << "\n  " << kernels[1].reason << "\n";
  const bool ok = r.built && r.failing == std::vector<std::string>{"bad"} &&
                  kernels[0].status == "translated" && kernels[1].status == "unsupported";
  return ok ? 0 : 1;
}
