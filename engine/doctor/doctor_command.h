// `gc2cl doctor [--json]`: what this machine offers gc2cl. Every OpenCL platform and device (with
// the extensions that matter and the target profiles it satisfies), the host C++ compiler, the
// optional libraries behind the cuBLAS/cuFFT/cuSOLVER emulations and verify's FFT reference, and
// the cache folder. Exit 0 unless the output cannot be written: a machine without OpenCL is a
// finding, not an error.
#pragma once
#include <cstdint>

#include "pipeline/translate.h"

namespace gc2cl {

// `cache_cap`: the verify area's cap (cache_limit.h), shown with the cache.
CommandResult run_doctor(bool json, std::uint64_t cache_cap);

}  // namespace gc2cl
