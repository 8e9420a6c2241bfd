// libOpenCL opened at run time (dlopen), once per process, with the entry points gc2cl calls: the
// engine has no link dependency on OpenCL, and a machine without it just has no devices. Shared
// by the build check (build_check.h), the device list (opencl_devices.h) and `gc2cl doctor`.
#pragma once
#ifndef CL_TARGET_OPENCL_VERSION
#define CL_TARGET_OPENCL_VERSION 120
#endif
#include <CL/cl.h>

#include <string>

namespace gc2cl {

struct OpenClLibrary {
  decltype(&clGetPlatformIDs) get_platforms = nullptr;
  decltype(&clGetDeviceIDs) get_devices = nullptr;
  decltype(&clGetDeviceInfo) device_info = nullptr;
  decltype(&clGetPlatformInfo) platform_info = nullptr;
  decltype(&clCreateContext) create_context = nullptr;
  decltype(&clReleaseContext) release_context = nullptr;
  decltype(&clCreateProgramWithSource) create_program = nullptr;
  decltype(&clBuildProgram) build_program = nullptr;
  decltype(&clGetProgramBuildInfo) build_info = nullptr;
  decltype(&clReleaseProgram) release_program = nullptr;
};

// The library, loaded on first call (thread-safe) and never unloaded (ICDs may register exit
// handlers); nullptr with *why ("libOpenCL.so.1 not found") when it cannot be used.
const OpenClLibrary* opencl_library(std::string* why);

}  // namespace gc2cl
