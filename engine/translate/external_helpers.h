// __device__ helpers one TU of an export defines and another calls (nvcc's relocatable device
// code: GPU Coder's reduce_codegen.cu defines coder::gpucoder::internal::minFunc_device for the
// TUs whose reductions use it). OpenCL programs are built per .cl, so a TU's .cl gets a copy of
// each external helper its device code calls, and of the external helpers those call.
#pragma once
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "source_text.h"
#include "structure.h"

namespace gc2cl {

struct ExternalHelper {
  std::string name;
  std::string file;           // defining TU, relative to the export root
  int line = 0;
  std::string signature;      // OpenCL signature (pointer parameters __global), no ';'
  std::string body;           // '{' .. '}' as written
  std::set<std::string> calls;  // other external helpers it calls
};

struct ExternalHelpers {
  std::vector<ExternalHelper> helpers;  // in inventory order; overloads share a name
  // The helpers `code` (device code of one TU) calls, directly or through each other, minus the
  // names the TU defines itself.
  std::vector<const ExternalHelper*> needed_by(const std::string& code,
                                               const std::set<std::string>& defined) const;
};

// Non-static __device__ / __host__ __device__ definitions of the given CUDA TUs.
ExternalHelpers find_external_helpers(
    const std::vector<std::pair<std::string, std::shared_ptr<const SourceText>>>& tus);

// A helper's OpenCL signature: pointer and array parameters __global, scalars as written, clang's
// overloadable attribute when `overloaded`. `name` replaces the function's own name when given.
std::string device_helper_signature(const Function& f, const std::string& bytes, bool overloaded,
                                    const std::vector<std::string>* spaces = nullptr,
                                    const std::string& name = "");

}  // namespace gc2cl
