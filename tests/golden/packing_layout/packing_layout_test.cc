// Proves that the packed-argument structs have the same layout on the host and on an OpenCL device:
// each kernel of packing_layout.cl stores its struct's sizeof and member offsets, which must equal
// the host compiler's. Exit 77 (skipped) without an OpenCL platform.
#define CL_TARGET_OPENCL_VERSION 120
#include <CL/cl.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "packing_layout.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  cl_uint n = 0;
  cl_platform_id platform = nullptr;
  if (clGetPlatformIDs(1, &platform, &n) != CL_SUCCESS || n == 0) {
    std::cout << "no OpenCL platform: skipped\n";
    return 77;
  }
  cl_device_id device = nullptr;
  if (clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 1, &device, nullptr) != CL_SUCCESS) return 77;
  cl_int err = CL_SUCCESS;
  cl_context ctx = clCreateContext(nullptr, 1, &device, nullptr, nullptr, &err);
  cl_command_queue q = clCreateCommandQueue(ctx, device, 0, &err);
  std::ifstream in(argv[1]);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string src = ss.str();
  const char* text = src.c_str();
  cl_program prog = clCreateProgramWithSource(ctx, 1, &text, nullptr, &err);
  if (clBuildProgram(prog, 1, &device, "-cl-std=CL1.2", nullptr, nullptr) != CL_SUCCESS) {
    char log[8192] = {0};
    clGetProgramBuildInfo(prog, device, CL_PROGRAM_BUILD_LOG, sizeof log - 1, log, nullptr);
    std::cout << "build failed:\n" << log << "\n";
    return 1;
  }
  int failures = 0;
  for (const LayoutCase& c : k_layout_cases) {
    const std::size_t slots = c.offsets.size() + 1;
    std::vector<cl_ulong> got(slots, ~0ULL);
    cl_mem buf = clCreateBuffer(ctx, CL_MEM_WRITE_ONLY, slots * sizeof(cl_ulong), nullptr, &err);
    cl_kernel k = clCreateKernel(prog, c.kernel, &err);
    clSetKernelArg(k, 0, sizeof buf, &buf);
    const std::size_t one = 1;
    clEnqueueNDRangeKernel(q, k, 1, nullptr, &one, &one, 0, nullptr, nullptr);
    clEnqueueReadBuffer(q, buf, CL_TRUE, 0, slots * sizeof(cl_ulong), got.data(), 0, nullptr, nullptr);
    bool ok = got[0] == c.size;
    for (std::size_t i = 0; i < c.offsets.size(); ++i) ok = ok && got[i + 1] == c.offsets[i];
    std::cout << c.kernel << ": host size " << c.size << ", device size " << got[0]
              << (ok ? ", offsets equal" : ", MISMATCH") << "\n";
    if (!ok) ++failures;
    clReleaseKernel(k);
    clReleaseMemObject(buf);
  }
  return failures == 0 ? 0 : 1;
}
