// The differential comparison of spec §5: feasibility masks, costs, winners and states of a
// variant's run against the reference (baseline) run, cycle by cycle.
#pragma once

#include <string>
#include <vector>

#include "frenet_driver.h"

namespace frenet {

struct CompareOptions {
  double cost_rel_tol = 1e-9;   // |dJ| <= tol * max(1, |J|) on candidates feasible in both
  double state_tol = 1e-9;      // |dx| <= tol * max(1, |x|) per state component
  bool compare_arrays = true;   // masks and costs (needs both runs to keep their arrays)
};

struct CompareReport {
  bool ok = true;
  std::vector<std::string> problems;  // one line per mismatch (capped), empty when ok
  int cycles = 0;
  long long mask_flips = 0;
  long long costs_compared = 0;
  double max_cost_rel_diff = 0.0;
  double max_state_diff = 0.0;
};

CompareReport compare_runs(const RunResult& reference, const RunResult& variant,
                           const CompareOptions& options);

}  // namespace frenet
