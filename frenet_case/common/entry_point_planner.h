// Adapts a generated entry point with the export's signature (gpucoder_export/frenet_planner.h:
// the baseline, the translated export) to the Planner interface.
#pragma once

#include <memory>
#include <string>

#include "frenet_driver.h"

namespace frenet {

// The C signature of frenet_planner() in gpucoder_export/frenet_planner.h, with rtwtypes spelled
// out (real_T = double, int32_T = int, boolean_T = bool).
using EntryPoint = void (*)(double s0, double v0, double a0, double d0, double dd0, double ddd0,
                            double nD, const double* knots, const double* coef,
                            const double* obstacles, double R_ROBOT, double V_MAX, double A_MAX,
                            double K_MAX, double K_J, double K_T, double K_D, double K_LAT,
                            double K_LON, double V_REF, double* cost_data, int* cost_size,
                            bool* feasible_data, int* feasible_size, double* winner,
                            double* nFeasible, double* nextState);

// After each call, `check` (when given) reports a failure the entry point cannot return itself
// (the CUDA/OpenCL runtime's last error): false with a message fails the cycle. `finish`, when
// given, runs when the planner is destroyed (the export's _terminate).
using CallCheck = bool (*)(std::string& error);
std::unique_ptr<Planner> make_entry_point_planner(EntryPoint entry, void (*finish)() = nullptr,
                                                  CallCheck check = nullptr);

}  // namespace frenet
