// frenet_diff: the differential test of spec §5 for one variant against the baseline, open loop
// (the baseline's 45 input states fed to the variant) or closed loop. Exit 0 pass, 1 mismatch,
// 2 usage, 77 skipped (variant not built or no OpenCL device here).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "frenet_compare.h"
#include "variants.h"

int main(int argc, char** argv)
{
  if (argc != 5) {
    std::fprintf(stderr, "usage: frenet_diff VARIANT CANDIDATES CYCLES open|closed\n");
    return 2;
  }
  const std::string variant = argv[1];
  const int n_d = frenet::lateral_count_for_candidates(std::atoll(argv[2]));
  const int cycles = std::atoi(argv[3]);
  const std::string mode = argv[4];
  if (n_d == 0 || cycles <= 0 || (mode != "open" && mode != "closed")) {
    std::fprintf(stderr, "frenet_diff: bad arguments\n");
    return 2;
  }
  std::string error;
  bool unavailable = false;
  auto reference = frenet::make_variant("baseline", error, unavailable);
  const frenet::RunResult ref =
      frenet::run_closed_loop(*reference, n_d, cycles, 0, frenet::KeepArrays::yes);
  if (!ref.ok) {
    std::fprintf(stderr, "frenet_diff: baseline run failed: %s\n", ref.error.c_str());
    return 1;
  }
  auto planner = frenet::make_variant(variant, error, unavailable);
  if (!planner) {
    std::fprintf(stderr, "frenet_diff: %s%s\n", error.c_str(), unavailable ? ": skipped" : "");
    return unavailable ? 77 : 1;
  }
  frenet::RunResult run;
  if (mode == "open") {
    std::vector<frenet::State> inputs;
    for (const frenet::CycleRecord& r : ref.cycles) inputs.push_back(r.input);
    run = frenet::run_open_loop(*planner, n_d, inputs, 0, frenet::KeepArrays::yes);
  } else {
    run = frenet::run_closed_loop(*planner, n_d, cycles, 0, frenet::KeepArrays::yes);
  }
  const frenet::CompareReport report = frenet::compare_runs(ref, run, frenet::CompareOptions{});
  std::printf("%s %s loop, %d candidates x %d cycles: %s; %lld costs compared, max relative cost "
              "difference %.3g, max state difference %.3g, %lld mask flips\n",
              variant.c_str(), mode.c_str(), n_d * 100, report.cycles,
              report.ok ? "match" : "MISMATCH", report.costs_compared, report.max_cost_rel_diff,
              report.max_state_diff, report.mask_flips);
  for (const std::string& p : report.problems) std::printf("  %s\n", p.c_str());
  return report.ok ? 0 : 1;
}
