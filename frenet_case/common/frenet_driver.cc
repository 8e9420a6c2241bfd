#include "frenet_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <sys/resource.h>

namespace frenet {
namespace {

bool run_cycle(Planner& planner, const State& input, int n_d, int index, CycleRecord& record,
               std::string& error)
{
  record.input = input;
  const auto start = std::chrono::steady_clock::now();
  const bool ran = planner.plan(input, n_d, record.output, error);
  const auto stop = std::chrono::steady_clock::now();
  record.seconds = std::chrono::duration<double>(stop - start).count();
  if (!ran) {
    error = "cycle " + std::to_string(index) + ": " + error;
    return false;
  }
  CycleOutput& out = record.output;
  if (out.winner >= 0 && static_cast<size_t>(out.winner) < out.cost.size()) {
    out.winner_cost = out.cost[static_cast<size_t>(out.winner)];
  }
  if (out.winner < 0) {
    error = "cycle " + std::to_string(index) + ": no feasible candidate (scenario failed)";
    return false;
  }
  return true;
}

bool warm_up(Planner& planner, int n_d, int warmup, RunResult& result)
{
  for (int w = 0; w < warmup; ++w) {
    CycleRecord scratch;
    if (!run_cycle(planner, k_initial_state, n_d, -1 - w, scratch, result.error)) {
      result.ok = false;
      return false;
    }
  }
  return true;
}

double process_cpu_seconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void drop_arrays(CycleOutput& out)
{
  std::vector<double>().swap(out.cost);
  std::vector<unsigned char>().swap(out.feasible);
}

}  // namespace

RunResult run_closed_loop(Planner& planner, int n_d, int cycles, int warmup, KeepArrays keep)
{
  RunResult result;
  if (!warm_up(planner, n_d, warmup, result)) return result;
  State state = k_initial_state;
  result.cycles.reserve(static_cast<size_t>(cycles));
  const double cpu_start = process_cpu_seconds();
  for (int i = 0; i < cycles; ++i) {
    result.cycles.emplace_back();
    CycleRecord& record = result.cycles.back();
    if (!run_cycle(planner, state, n_d, i, record, result.error)) {
      result.ok = false;
      return result;
    }
    state = record.output.next;
    if (keep == KeepArrays::no) drop_arrays(record.output);
  }
  result.cpu_seconds = process_cpu_seconds() - cpu_start;
  return result;
}

RunResult run_open_loop(Planner& planner, int n_d, const std::vector<State>& inputs, int warmup,
                        KeepArrays keep)
{
  RunResult result;
  if (!warm_up(planner, n_d, warmup, result)) return result;
  result.cycles.reserve(inputs.size());
  const double cpu_start = process_cpu_seconds();
  for (size_t i = 0; i < inputs.size(); ++i) {
    result.cycles.emplace_back();
    CycleRecord& record = result.cycles.back();
    if (!run_cycle(planner, inputs[i], n_d, static_cast<int>(i), record, result.error)) {
      result.ok = false;
      return result;
    }
    if (keep == KeepArrays::no) drop_arrays(record.output);
  }
  result.cpu_seconds = process_cpu_seconds() - cpu_start;
  return result;
}

std::string trace_line(int cycle, const CycleOutput& out)
{
  const double cost = out.winner >= 0 ? out.winner_cost : std::nan("");
  char line[160];
  std::snprintf(line, sizeof line, "cycle=%d winner=%d cost=%.15g feasible=%d", cycle, out.winner,
                cost, out.n_feasible);
  return line;
}

TimingSummary summarize_times(const RunResult& run)
{
  TimingSummary summary;
  std::vector<double> ms;
  for (const CycleRecord& record : run.cycles) ms.push_back(record.seconds * 1e3);
  if (ms.empty()) return summary;
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  summary.median_ms = n % 2 == 1 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  summary.max_ms = ms.back();
  summary.min_ms = ms.front();
  summary.cpu_ms_per_cycle = run.cpu_seconds * 1e3 / static_cast<double>(n);
  return summary;
}

}  // namespace frenet
