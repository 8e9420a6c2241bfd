// What names the OpenCL device a .cl was built on, for the verification cache's keys, without
// starting the platform when nothing changed: starting PoCL (loading LLVM and clang) costs more
// than a warm translation. The first run that starts the platform records the device's names and
// versions with the size, mtime and inode of every shared object the process then had mapped
// (the ICD loader, PoCL, LLVM, ...); a later run reuses the record while those objects, the ICD
// files, the OpenCL/PoCL environment and the CPU are unchanged, like ccache's compiler check.
#pragma once
#include <optional>
#include <string>

#include "pipeline/verify_cache.h"

namespace gc2cl {

// The device's identity from the record when it still holds ("" when there is none or it is stale).
// `selector` is the --device the device was chosen by ("" = the default device): one record each.
std::string recorded_device_identity(const VerifyCache& cache, const std::string& selector = "");

// Records `names` (platform and device names, versions) for the platform this process started:
// to be called right after creating its context. Returns the identity (as recorded_device_identity).
std::string record_device_identity(const VerifyCache& cache, const std::string& names,
                                   const std::string& selector = "");

}  // namespace gc2cl
