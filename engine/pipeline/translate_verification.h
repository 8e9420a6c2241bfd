// What `gc2cl translate` verifies its output with, the real-exports issue's meaning of
// "translated": every .cl built on the OpenCL device (started only when the verification cache
// lacks a result) and every .cpp compiled by the system C++ compiler (CXX, with the helper
// runtime's precompiled header), both through the verification cache.
#pragma once
#include <memory>
#include <string>

#include "pipeline/build_check.h"
#include "pipeline/inventory.h"
#include "pipeline/out_dir.h"
#include "pipeline/translate.h"
#include "pipeline/verify_cache.h"
#include "target_profile.h"

namespace gc2cl {

struct TranslateVerification {
  BuildCheck check;                                        // handed to translate_export
  std::shared_ptr<CacheHits> hits = std::make_shared<CacheHits>();  // results the cache held
  bool missing_platform = false;                           // no OpenCL platform: nothing was built
  std::string device_error;   // --device matches no device: the run stops (exit 2), listing them
  std::unique_ptr<VerifyCache> cache;                      // what check's callbacks look results up in
};

// The checks for `options` (none with --no-check; notes in check.notes for what was skipped).
// `inventory` is the export's; `writer` is where the .cpp files are compiled and must outlive the
// result.
std::unique_ptr<TranslateVerification> make_translate_verification(const TranslateOptions& options,
                                                                   const TargetProfile& target,
                                                                   const Inventory& inventory,
                                                                   const OutDirWriter& writer);

}  // namespace gc2cl
