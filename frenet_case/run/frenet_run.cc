// frenet_run: runs one planner variant over the FOT scenario and prints per-cycle traces or a
// timing summary. Exit codes: 0 ok, 1 run failed (no feasible candidate, runtime error), 2 usage,
// 3 variant not built or not runnable on this machine.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "frenet_driver.h"
#include "variants.h"

namespace {

struct Options {
  std::string variant = "baseline";
  long long candidates = 4000;
  int cycles = 45;
  int warmup = 1;
  int repeat = 1;
  bool trace = false;
  std::string open_loop;    // read input states from this file
  std::string dump_states;  // write the closed loop's input states here
};

int usage(const char* message)
{
  if (message) std::fprintf(stderr, "frenet_run: %s\n", message);
  std::fprintf(stderr,
               "usage: frenet_run --variant baseline|translated|handwritten|simulink [--candidates N]\n"
               "                  [--cycles 45] [--trace] [--open-loop FILE] [--dump-states FILE]\n"
               "                  [--warmup 1] [--repeat 1]\n"
               "  --candidates  4000 + k*1000, at most 400000 (spec 2.8)\n"
               "  --trace       one line per cycle: cycle=<i> winner=<c> cost=<J> feasible=<n>\n"
               "  --open-loop   run one cycle per state in FILE (as written by --dump-states)\n"
               "  --warmup      untimed calls before the timed cycles\n");
  return 2;
}

bool parse_int(const char* text, long long& value)
{
  char* end = nullptr;
  value = std::strtoll(text, &end, 10);
  return end && *end == '\0' && end != text;
}

bool parse(int argc, char** argv, Options& opt, std::string& error)
{
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char*& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    const char* v = nullptr;
    long long n = 0;
    if (arg == "--trace") {
      opt.trace = true;
    } else if (arg == "--variant" && value(v)) {
      opt.variant = v;
    } else if (arg == "--candidates" && value(v) && parse_int(v, n)) {
      opt.candidates = n;
    } else if (arg == "--cycles" && value(v) && parse_int(v, n) && n > 0) {
      opt.cycles = static_cast<int>(n);
    } else if (arg == "--warmup" && value(v) && parse_int(v, n) && n >= 0) {
      opt.warmup = static_cast<int>(n);
    } else if (arg == "--repeat" && value(v) && parse_int(v, n) && n > 0) {
      opt.repeat = static_cast<int>(n);
    } else if (arg == "--open-loop" && value(v)) {
      opt.open_loop = v;
    } else if (arg == "--dump-states" && value(v)) {
      opt.dump_states = v;
    } else {
      error = "bad argument '" + arg + "'";
      return false;
    }
  }
  return true;
}

bool read_states(const std::string& path, std::vector<frenet::State>& states)
{
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    double v[6];
    const char* p = line.c_str();
    for (double& x : v) {
      char* end = nullptr;
      x = std::strtod(p, &end);
      if (end == p) return false;
      p = end;
    }
    states.push_back(frenet::State{v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  return !states.empty();
}

bool write_states(const std::string& path, const frenet::RunResult& run)
{
  FILE* out = std::fopen(path.c_str(), "w");
  if (!out) return false;
  for (const frenet::CycleRecord& r : run.cycles) {
    const frenet::State& s = r.input;
    std::fprintf(out, "%a %a %a %a %a %a\n", s.s, s.v, s.a, s.d, s.dd, s.ddd);
  }
  return std::fclose(out) == 0;
}

}  // namespace

int main(int argc, char** argv)
{
  Options opt;
  std::string error;
  if (!parse(argc, argv, opt, error)) return usage(error.c_str());
  const int n_d = frenet::lateral_count_for_candidates(opt.candidates);
  if (n_d == 0) return usage("--candidates must be 4000 + k*1000, at most 400000");
  std::vector<frenet::State> inputs;
  if (!opt.open_loop.empty() && !read_states(opt.open_loop, inputs)) {
    std::fprintf(stderr, "frenet_run: cannot read states from %s\n", opt.open_loop.c_str());
    return 2;
  }

  bool unavailable = false;
  std::unique_ptr<frenet::Planner> planner = frenet::make_variant(opt.variant, error, unavailable);
  if (!planner) {
    std::fprintf(stderr, "frenet_run: %s\n", error.c_str());
    return unavailable ? 3 : 1;
  }

  for (int rep = 0; rep < opt.repeat; ++rep) {
    const frenet::RunResult run =
        inputs.empty()
            ? frenet::run_closed_loop(*planner, n_d, opt.cycles, opt.warmup, frenet::KeepArrays::no)
            : frenet::run_open_loop(*planner, n_d, inputs, opt.warmup, frenet::KeepArrays::no);
    if (opt.trace) {
      for (size_t i = 0; i < run.cycles.size(); ++i) {
        std::printf("%s\n", frenet::trace_line(static_cast<int>(i), run.cycles[i].output).c_str());
      }
    } else if (!run.cycles.empty()) {
      const frenet::TimingSummary t = frenet::summarize_times(run);
      int fmin = run.cycles[0].output.n_feasible;
      int fmax = fmin;
      for (const frenet::CycleRecord& r : run.cycles) {
        fmin = std::min(fmin, r.output.n_feasible);
        fmax = std::max(fmax, r.output.n_feasible);
      }
      const frenet::State& f = run.cycles.back().output.next;
      std::printf("variant=%s candidates=%lld cycles=%zu median_ms=%.3f max_ms=%.3f min_ms=%.3f "
                  "cpu_ms=%.3f feasible=%d..%d final_s=%.6f final_v=%.6f final_d=%.6f\n",
                  opt.variant.c_str(), opt.candidates, run.cycles.size(), t.median_ms, t.max_ms,
                  t.min_ms, t.cpu_ms_per_cycle, fmin, fmax, f.s, f.v, f.d);
    }
    if (!run.ok) {
      std::fprintf(stderr, "frenet_run: %s\n", run.error.c_str());
      return 1;
    }
    if (!opt.dump_states.empty() && rep == 0 && !write_states(opt.dump_states, run)) {
      std::fprintf(stderr, "frenet_run: cannot write %s\n", opt.dump_states.c_str());
      return 1;
    }
  }
  return 0;
}
