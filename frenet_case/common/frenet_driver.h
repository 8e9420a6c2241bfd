// The closed- and open-loop drivers every variant runs under, the per-cycle record, timing summary
// and the trace format of frenet_run (frenet_spec.md §2.4).
#pragma once

#include <string>
#include <vector>

#include "frenet_scenario.h"

namespace frenet {

// What one planning cycle returns, in the same form for every variant.
struct CycleOutput {
  std::vector<double> cost;             // per candidate; undefined where infeasible
  std::vector<unsigned char> feasible;  // per candidate, 0 or 1
  int winner = -1;                      // 0-based candidate index c, -1 when none is feasible
  int n_feasible = 0;
  double winner_cost = 0.0;  // cost[winner], filled in by the driver
  State next{};
};

// One planner variant. `plan` returns false (and says why in `error`) when the variant could not
// run the cycle at all; "no feasible candidate" is a normal result (winner = -1).
class Planner {
 public:
  virtual ~Planner() = default;
  virtual bool plan(const State& state, int n_d, CycleOutput& out, std::string& error) = 0;
};

struct CycleRecord {
  State input{};
  CycleOutput output;
  double seconds = 0.0;  // end-to-end time of the plan() call
};

struct RunResult {
  std::vector<CycleRecord> cycles;
  bool ok = true;     // false: a cycle failed to run or had no feasible candidate
  double cpu_seconds = 0.0;  // process CPU time (all threads) over the timed cycles
  std::string error;  // why, when !ok
};

enum class KeepArrays { no, yes };

// Runs `cycles` planning cycles from the initial state, each cycle starting at the previous
// winner's next state. `warmup` untimed calls on the initial state come first (program builds and
// first-touch allocations stay out of the per-cycle times). With KeepArrays::no the per-candidate
// arrays are dropped after each cycle to keep memory flat for large sweeps.
RunResult run_closed_loop(Planner& planner, int n_d, int cycles, int warmup, KeepArrays keep);

// Runs one cycle per given input state (the open-loop differential test).
RunResult run_open_loop(Planner& planner, int n_d, const std::vector<State>& inputs, int warmup,
                        KeepArrays keep);

// `cycle=<i> winner=<c> cost=<J %.15g> feasible=<n>`; winner -1 and cost nan when none.
std::string trace_line(int cycle, const CycleOutput& out);

struct TimingSummary {
  double median_ms = 0.0;
  double max_ms = 0.0;
  double min_ms = 0.0;
  double cpu_ms_per_cycle = 0.0;  // load-robust: CPU time of the process per cycle, all threads
};
TimingSummary summarize_times(const RunResult& run);

}  // namespace frenet
