// Builds OpenCL C files on the first available OpenCL device, as the runtime would
// (-cl-std=CL1.2, -I helper_runtime/device, -I the file's folder), and creates every kernel.
//   cl_build_check DEVICE_INCLUDE_DIR FILE.cl...
// Exit 0: all built; 1: a build failed (log printed); 77: no OpenCL platform (test skipped).
#define CL_TARGET_OPENCL_VERSION 120
#include <CL/cl.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: cl_build_check DEVICE_INCLUDE_DIR FILE.cl...\n";
    return 2;
  }
  cl_uint platforms = 0;
  if (clGetPlatformIDs(0, nullptr, &platforms) != CL_SUCCESS || platforms == 0) {
    std::cout << "no OpenCL platform: skipped\n";
    return 77;
  }
  std::vector<cl_platform_id> ids(platforms);
  clGetPlatformIDs(platforms, ids.data(), nullptr);
  cl_device_id device = nullptr;
  for (cl_platform_id p : ids)
    if (clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, 1, &device, nullptr) == CL_SUCCESS) break;
  if (device == nullptr) {
    std::cout << "no OpenCL device: skipped\n";
    return 77;
  }
  cl_int err = CL_SUCCESS;
  cl_context ctx = clCreateContext(nullptr, 1, &device, nullptr, nullptr, &err);
  if (err != CL_SUCCESS) {
    std::cout << "cannot create an OpenCL context: skipped\n";
    return 77;
  }
  int failures = 0;
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string src = ss.str();
    const char* text = src.c_str();
    cl_program prog = clCreateProgramWithSource(ctx, 1, &text, nullptr, &err);
    const std::string dir = std::filesystem::path(argv[i]).parent_path().string();
    const std::string options = "-cl-std=CL1.2 -I " + std::string(argv[1]) + " -I " +
                                (dir.empty() ? "." : dir);
    err = clBuildProgram(prog, 1, &device, options.c_str(), nullptr, nullptr);
    size_t log_size = 0;
    clGetProgramBuildInfo(prog, device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &log_size);
    std::string log(log_size, '\0');
    clGetProgramBuildInfo(prog, device, CL_PROGRAM_BUILD_LOG, log_size, log.data(), nullptr);
    if (err != CL_SUCCESS) {
      std::cout << argv[i] << ": build failed (" << err << ")\n" << log << "\n";
      ++failures;
    } else {
      cl_uint kernels = 0;
      err = clCreateKernelsInProgram(prog, 0, nullptr, &kernels);
      std::cout << argv[i] << ": built, " << kernels << " kernel(s)\n";
      if (err != CL_SUCCESS) ++failures;
    }
    clReleaseProgram(prog);
  }
  clReleaseContext(ctx);
  return failures == 0 ? 0 : 1;
}
