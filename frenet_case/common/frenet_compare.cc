#include "frenet_compare.h"

#include <algorithm>
#include <cmath>

namespace frenet {
namespace {

constexpr size_t k_max_problems = 20;

void problem(CompareReport& report, const std::string& line)
{
  report.ok = false;
  if (report.problems.size() < k_max_problems) report.problems.push_back(line);
}

// NaN equals NaN; a NaN on one side only, or different infinities, is an infinite difference, so
// no comparison below can pass it as "within tolerance".
double rel_diff(double a, double b)
{
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0.0 : HUGE_VAL;
  if (a == b) return 0.0;
  if (std::isinf(a) || std::isinf(b)) return HUGE_VAL;
  return std::abs(a - b) / std::max(1.0, std::abs(a));
}

double state_diff(const State& a, const State& b)
{
  const double pa[6] = {a.s, a.v, a.a, a.d, a.dd, a.ddd};
  const double pb[6] = {b.s, b.v, b.a, b.d, b.dd, b.ddd};
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) worst = std::max(worst, rel_diff(pa[k], pb[k]));
  return worst;
}

}  // namespace

CompareReport compare_runs(const RunResult& ref, const RunResult& var, const CompareOptions& opt)
{
  CompareReport report;
  if (!ref.ok) problem(report, "reference run failed: " + ref.error);
  if (!var.ok) problem(report, "variant run failed: " + var.error);
  if (ref.cycles.size() != var.cycles.size()) {
    problem(report, "cycle counts differ: " + std::to_string(ref.cycles.size()) + " vs " +
                        std::to_string(var.cycles.size()));
  }
  const size_t n = std::min(ref.cycles.size(), var.cycles.size());
  report.cycles = static_cast<int>(n);
  for (size_t i = 0; i < n; ++i) {
    const CycleOutput& a = ref.cycles[i].output;
    const CycleOutput& b = var.cycles[i].output;
    const std::string at = "cycle " + std::to_string(i) + ": ";
    const double in_diff = state_diff(ref.cycles[i].input, var.cycles[i].input);
    report.max_state_diff = std::max(report.max_state_diff, in_diff);
    if (!(in_diff <= opt.state_tol)) problem(report, at + "input states differ");
    if (a.winner != b.winner) {
      problem(report, at + "winner " + std::to_string(a.winner) + " vs " + std::to_string(b.winner));
    }
    if (a.n_feasible != b.n_feasible) {
      problem(report, at + "feasible count " + std::to_string(a.n_feasible) + " vs " +
                          std::to_string(b.n_feasible));
    }
    const double next_diff = state_diff(a.next, b.next);
    report.max_state_diff = std::max(report.max_state_diff, next_diff);
    if (!(next_diff <= opt.state_tol)) problem(report, at + "next states differ");
    if (a.winner >= 0 && b.winner >= 0) {
      const double d = rel_diff(a.winner_cost, b.winner_cost);
      report.max_cost_rel_diff = std::max(report.max_cost_rel_diff, d);
      if (!(d <= opt.cost_rel_tol)) problem(report, at + "winner costs differ");
    }
    if (!opt.compare_arrays) continue;
    if (a.feasible.size() != b.feasible.size() || a.cost.size() != b.cost.size() ||
        a.cost.size() != a.feasible.size()) {
      problem(report, at + "array sizes differ");
      continue;
    }
    for (size_t c = 0; c < a.feasible.size(); ++c) {
      if ((a.feasible[c] != 0) != (b.feasible[c] != 0)) {
        ++report.mask_flips;
        problem(report, at + "feasibility of candidate " + std::to_string(c) + " differs");
        continue;
      }
      if (!a.feasible[c]) continue;
      ++report.costs_compared;
      const double d = rel_diff(a.cost[c], b.cost[c]);
      report.max_cost_rel_diff = std::max(report.max_cost_rel_diff, d);
      if (!(d <= opt.cost_rel_tol)) {
        problem(report, at + "cost of candidate " + std::to_string(c) + " differs");
      }
    }
  }
  return report;
}

}  // namespace frenet
