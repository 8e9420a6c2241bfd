// The planner variants frenet_run and the differential tests can run, by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "frenet_driver.h"

namespace frenet {

// "baseline", "handwritten", "translated", "simulink" (the Simulink ERT export, translated). Returns nullptr and sets `error` when the variant is
// not built into this executable or cannot start (no OpenCL device, say); `unavailable` then says
// whether it is missing from the build or this machine (a skip, not a failure).
std::unique_ptr<Planner> make_variant(const std::string& name, std::string& error,
                                      bool& unavailable);

std::vector<std::string> built_variants();

}  // namespace frenet
