// frenet_bench: per-cycle end-to-end latency of the Frenet planner variants (issue 6). Each run of
// 45 cycles is a child process (this executable again, --worker) so that GC2CL_CLUSTERS /
// GC2CL_WAIT, read at runtime initialisation, can differ per run; runs are interleaved variant by
// variant and configuration by configuration, so that machine load hits them alike. A benchmark,
// not a test: it asserts nothing about time.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "frenet_driver.h"
#include "frenet_scenario.h"
#include "handwritten_planner.h"
#include "variants.h"

#if FRENET_HAVE_TRANSLATED
#include "opencl_helper.h"
#endif

namespace {

#ifndef FRENET_BENCH_TARGET
#define FRENET_BENCH_TARGET "pocl-cpu"
#endif

const char* const k_usage =
    "usage: frenet_bench [--variants baseline,translated,handwritten,simulink] [--candidates N[,N...]]\n"
    "                    [--cycles 45] [--repeat R] [--clusters 1,2,...] [--wait block,poll]\n"
    "                    [--target pocl-cpu|kalray-mppa-coolidge2] [--budget-ms B] [--json]\n"
    "                    [--cores-per-cluster K]\n"
    "  --cores-per-cluster K: PoCL gets clusters*K worker threads (POCL_MAX_PTHREAD_COUNT), so a\n"
    "  cluster is K cores, as a Kalray compute cluster is a fixed unit (default 0: the whole device,\n"
    "  split into the sub-devices).\n"
    "  variants run in child processes, interleaved run by run; translated_kalray (or\n"
    "  --target kalray-mppa-coolidge2) runs the packed Kalray translation (frenet_bench_kalray).\n"
    "  --budget-ms B: largest candidate count (4000 + k*1000) whose max per-cycle time over the\n"
    "  cycles stays within B (bisection over the grid; median over R runs of the per-run max).\n";

struct Options {
  std::vector<std::string> variants{"baseline", "translated", "handwritten"};
  std::vector<long long> candidates{4000};
  std::vector<int> clusters{1};
  std::vector<std::string> waits{"block"};
  std::string target = "pocl-cpu";
  int cycles = 45;
  int repeat = 5;
  double budget_ms = 0.0;
  int cores_per_cluster = 0;
  bool json = false;
};

int g_cores_per_cluster = 0;  // Options::cores_per_cluster, for run_child

std::vector<std::string> split(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

bool parse_ll(const std::string& text, long long& value)
{
  char* end = nullptr;
  value = std::strtoll(text.c_str(), &end, 10);
  return end && *end == '\0' && !text.empty();
}

// --- worker: one run of `cycles` closed-loop cycles in this process ---------------------------

struct WorkerResult {
  double first_call_ms = 0.0;  // program build + first-launch compilation + one cycle
  double cpu_ms = 0.0;         // process CPU time per timed cycle
  std::vector<double> cycle_ms;
  std::vector<double> kernel_ms;  // empty for the baseline
  std::string pinning;            // "pinned (why)" / "unpinned (why)"; empty for the baseline
  std::string error;
};

double process_cpu_seconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Kernel time of the cycle just run, -1 when the variant has no profile.
double kernel_ms_of_last_cycle(const std::string& variant)
{
  if (variant == "handwritten") return frenet::handwritten_last_kernel_ms();
#if FRENET_HAVE_TRANSLATED
  if (variant == "translated") {
    const gc2cl::ProfileSnapshot snap = gc2cl::profile_snapshot();
    return snap.enabled ? snap.kernel_ms : -1.0;
  }
#endif
  return -1.0;
}

void reset_profile(const std::string& variant)
{
#if FRENET_HAVE_TRANSLATED
  if (variant == "translated") gc2cl::profile_reset();
#else
  (void)variant;
#endif
}

int run_worker(const std::string& variant, long long candidates, int cycles)
{
  using clock = std::chrono::steady_clock;
  const int n_d = frenet::lateral_count_for_candidates(candidates);
  if (n_d == 0) {
    std::printf("error bad candidate count\n");
    return 2;
  }
  std::string error;
  bool unavailable = false;
  const auto t_make = clock::now();
  std::unique_ptr<frenet::Planner> planner = frenet::make_variant(variant, error, unavailable);
  if (!planner) {
    std::printf("error %s\n", error.c_str());
    return unavailable ? 3 : 1;
  }
  // Warm-up: the first call builds the program and compiles the kernels for this launch shape.
  frenet::CycleOutput out;
  if (!planner->plan(frenet::k_initial_state, n_d, out, error)) {
    std::printf("error %s\n", error.c_str());
    return 1;
  }
  const double first_ms = std::chrono::duration<double, std::milli>(clock::now() - t_make).count();
  WorkerResult r;
  r.first_call_ms = first_ms;
  frenet::State state = frenet::k_initial_state;
  const double cpu0 = process_cpu_seconds();
  double cpu_profile = 0.0;  // CPU spent reading profiles, kept out of cpu_ms
  for (int i = 0; i < cycles; ++i) {
    reset_profile(variant);
    const auto start = clock::now();
    const bool ran = planner->plan(state, n_d, out, error);
    const auto stop = clock::now();
    if (!ran) {
      std::printf("error cycle %d: %s\n", i, error.c_str());
      return 1;
    }
    const double c0 = process_cpu_seconds();
    const double k = kernel_ms_of_last_cycle(variant);
    cpu_profile += process_cpu_seconds() - c0;
    r.cycle_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    if (k >= 0.0) r.kernel_ms.push_back(k);
    state = out.next;
  }
  r.cpu_ms = (process_cpu_seconds() - cpu0 - cpu_profile) * 1e3 / cycles;
#if FRENET_HAVE_TRANSLATED
  // Each child decides for itself (its POCL_MAX_PTHREAD_COUNT differs from configuration to
  // configuration); the decision was made before the variant's first OpenCL call.
  if (variant != "baseline") {
    std::string why;
    const bool pinned = gc2cl::prepare_pocl_workers(&why);
    std::printf("pinning %s (%s)\n", pinned ? "pinned" : "unpinned", why.c_str());
  }
#endif
  std::printf("first_call_ms %.6f\ncpu_ms %.6f\ncycle_ms", r.first_call_ms, r.cpu_ms);
  for (double v : r.cycle_ms) std::printf(" %.6f", v);
  std::printf("\nkernel_ms");
  for (double v : r.kernel_ms) std::printf(" %.6f", v);
  std::printf("\n");
  return 0;
}

// --- orchestrator -------------------------------------------------------------------------------

std::string self_path()
{
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  buf[n] = '\0';
  return buf;
}

struct Config {
  std::string variant;  // as reported
  std::string exe;      // which executable runs it
  std::string worker_variant;
  std::string target;   // pocl-cpu, kalray-mppa-coolidge2, or "-" for the baseline
  long long candidates = 0;
  int clusters = 1;
  std::string wait = "block";
};

bool run_child(const Config& c, int cycles, WorkerResult& r)
{
  int fds[2];
  if (pipe(fds) != 0) {
    r.error = "pipe failed";
    return false;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    r.error = "fork failed";
    return false;
  }
  if (pid == 0) {
    dup2(fds[1], 1);
    // The runtime's exit-time profile table and PoCL's build notes would drown the results; a
    // failing worker says why on stdout ("error ..."). Rerun one by hand to see its stderr:
    // frenet_bench --worker VARIANT CANDIDATES CYCLES.
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) dup2(null_fd, 2);
    close(fds[0]);
    close(fds[1]);
    setenv("GC2CL_CLUSTERS", std::to_string(c.clusters).c_str(), 1);
    setenv("GC2CL_WAIT", c.wait == "-" ? "block" : c.wait.c_str(), 1);
    setenv("GC2CL_PROFILE", "1", 1);
    if (g_cores_per_cluster > 0) {
      setenv("POCL_MAX_PTHREAD_COUNT", std::to_string(c.clusters * g_cores_per_cluster).c_str(), 1);
    }
    const std::string n = std::to_string(c.candidates);
    const std::string k = std::to_string(cycles);
    execl(c.exe.c_str(), c.exe.c_str(), "--worker", c.worker_variant.c_str(), n.c_str(), k.c_str(),
          static_cast<char*>(nullptr));
    std::printf("error cannot exec %s\n", c.exe.c_str());
    std::fflush(stdout);
    _exit(127);
  }
  close(fds[1]);
  std::string text;
  char buf[65536];
  ssize_t got;
  while ((got = read(fds[0], buf, sizeof buf)) > 0) text.append(buf, static_cast<size_t>(got));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string key;
    ls >> key;
    double v = 0.0;
    if (key == "first_call_ms") {
      ls >> r.first_call_ms;
    } else if (key == "cpu_ms") {
      ls >> r.cpu_ms;
    } else if (key == "cycle_ms") {
      while (ls >> v) r.cycle_ms.push_back(v);
    } else if (key == "kernel_ms") {
      while (ls >> v) r.kernel_ms.push_back(v);
    } else if (key == "pinning") {
      r.pinning = line.substr(8);
    } else if (key == "error") {
      r.error = line.substr(6);
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    if (r.error.empty()) r.error = "worker failed (status " + std::to_string(status) + ")";
    return false;
  }
  return !r.cycle_ms.empty();
}

double quantile(std::vector<double> v, double q)
{
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  if (q >= 1.0) return v.back();
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1.0 - f) + v[i + 1] * f : v[i];
}

struct Accum {
  std::vector<double> cycle_ms, kernel_ms, host_ms, first_ms, cpu_ms, run_median_ms;
  std::string pinning;  // the children's PoCL worker pinning, as they reported it ("" for none)
};

std::string machine_line()
{
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 0) load[0] = NAN;
  char text[128];
  std::snprintf(text, sizeof text, "%ld cores, load %.2f %.2f %.2f", sysconf(_SC_NPROCESSORS_ONLN),
                load[0], load[1], load[2]);
  return text;
}

// baseline_median_ms: the baseline's median at the same candidate count in the same run (0: none).
void print_result(const Options& opt, const Config& c, const Accum& a, double baseline_median_ms)
{
  const double med = quantile(a.cycle_ms, 0.5);
  const double p90 = quantile(a.cycle_ms, 0.9);
  const double mx = quantile(a.cycle_ms, 1.0);
  if (opt.json) {
    std::printf("{\"variant\":\"%s\",\"target\":\"%s\",\"candidates\":%lld,\"clusters\":%d,"
                "\"wait\":\"%s\",\"cores_per_cluster\":%d,\"cycles\":%d,\"repeat\":%d,\"median_ms\":%.4f,"
                "\"p90_ms\":%.4f,\"max_ms\":%.4f,\"cpu_ms\":%.4f,\"first_call_ms\":%.2f",
                c.variant.c_str(), c.target.c_str(), c.candidates, c.clusters, c.wait.c_str(),
                c.variant == "baseline" ? 0 : opt.cores_per_cluster,
                opt.cycles, opt.repeat, med, p90, mx, quantile(a.cpu_ms, 0.5),
                quantile(a.first_ms, 0.5));
    if (!a.kernel_ms.empty()) {
      std::printf(",\"kernel_ms\":%.4f,\"host_overhead_ms\":%.4f", quantile(a.kernel_ms, 0.5),
                  quantile(a.host_ms, 0.5));
    }
    if (!a.pinning.empty()) {
      std::string text;
      for (char ch : a.pinning) {
        if (ch == '"' || ch == '\\') text += '\\';
        text += ch;
      }
      std::printf(",\"pinning\":\"%s\"", text.c_str());
    }
    std::printf(",\"run_medians_ms\":[");
    for (size_t i = 0; i < a.run_median_ms.size(); ++i) {
      std::printf("%s%.4f", i ? "," : "", a.run_median_ms[i]);
    }
    std::printf("]}\n");
  } else {
    std::printf("%-18s %-22s N=%-7lld clusters=%d wait=%-5s median %8.3f p90 %8.3f max %8.3f ms"
                "  cpu %7.3f ms  first call %8.1f ms",
                c.variant.c_str(), c.target.c_str(), c.candidates, c.clusters, c.wait.c_str(), med,
                p90, mx, quantile(a.cpu_ms, 0.5), quantile(a.first_ms, 0.5));
    if (!a.kernel_ms.empty()) {
      std::printf("  kernel %7.3f host %7.3f ms", quantile(a.kernel_ms, 0.5),
                  quantile(a.host_ms, 0.5));
    }
    if (baseline_median_ms > 0.0) std::printf("  speed-up %.2fx", baseline_median_ms / med);
    if (!a.pinning.empty()) std::printf("  workers %s", a.pinning.substr(0, a.pinning.find(' ')).c_str());
    std::printf("\n");
  }
  std::fflush(stdout);
}

bool accumulate(const WorkerResult& r, Accum& a)
{
  a.cycle_ms.insert(a.cycle_ms.end(), r.cycle_ms.begin(), r.cycle_ms.end());
  a.run_median_ms.push_back(quantile(r.cycle_ms, 0.5));
  a.first_ms.push_back(r.first_call_ms);
  a.cpu_ms.push_back(r.cpu_ms);
  a.pinning = r.pinning;
  if (r.kernel_ms.size() == r.cycle_ms.size()) {
    for (size_t i = 0; i < r.cycle_ms.size(); ++i) {
      a.kernel_ms.push_back(r.kernel_ms[i]);
      a.host_ms.push_back(r.cycle_ms[i] - r.kernel_ms[i]);
    }
  }
  return true;
}

// The configurations one --candidates value expands to: the baseline once (it has no clusters or
// wait), every OpenCL variant per (clusters, wait).
std::vector<Config> expand(const Options& opt, long long n, const std::string& self,
                           std::string& error)
{
  std::vector<Config> configs;
  const std::string dir = self.substr(0, self.rfind('/') + 1);
  for (const std::string& v : opt.variants) {
    if (v == "baseline") {
      configs.push_back(Config{v, self, v, "-", n, 1, "-"});
      continue;
    }
    if (v != "translated" && v != "handwritten" && v != "translated_kalray" && v != "simulink") {
      error = "unknown variant '" + v + "'";
      return {};
    }
    for (int k : opt.clusters) {
      for (const std::string& w : opt.waits) {
        Config c{v, self, v, opt.target, n, k, w};
        if (v == "handwritten") c.target = "-";
        if (v == "simulink") c.target = "pocl-cpu";  // the Simulink export is translated for it
        if (v == "translated_kalray" || (v == "translated" && opt.target != "pocl-cpu")) {
          c.variant = "translated";
          c.target = "kalray-mppa-coolidge2";
          c.worker_variant = "translated";
          c.exe = dir + "frenet_bench_kalray";
          if (access(c.exe.c_str(), X_OK) != 0) {
            error = "the Kalray translation is not built (" + c.exe + ")";
            return {};
          }
        }
        configs.push_back(c);
      }
    }
  }
  return configs;
}

int run_latency(const Options& opt, const std::string& self)
{
  std::fprintf(stderr, "# frenet_bench %s, %s\n", FRENET_BENCH_TARGET, machine_line().c_str());
  for (long long n : opt.candidates) {
    std::string error;
    const std::vector<Config> configs = expand(opt, n, self, error);
    if (configs.empty()) {
      std::fprintf(stderr, "frenet_bench: %s\n", error.c_str());
      return 2;
    }
    std::vector<Accum> acc(configs.size());
    for (int rep = 0; rep < opt.repeat; ++rep) {
      for (size_t i = 0; i < configs.size(); ++i) {
        WorkerResult r;
        if (!run_child(configs[i], opt.cycles, r)) {
          std::fprintf(stderr, "frenet_bench: %s N=%lld: %s\n", configs[i].variant.c_str(), n,
                       r.error.c_str());
          return r.error.find("no OpenCL") != std::string::npos ? 3 : 1;
        }
        accumulate(r, acc[i]);
      }
    }
    double baseline_ms = 0.0;
    for (size_t i = 0; i < configs.size(); ++i) {
      if (configs[i].variant == "baseline") baseline_ms = quantile(acc[i].cycle_ms, 0.5);
    }
    for (size_t i = 0; i < configs.size(); ++i) print_result(opt, configs[i], acc[i], baseline_ms);
  }
  std::fprintf(stderr, "# end, %s\n", machine_line().c_str());
  return 0;
}

// Max per-cycle time at n: the median over `repeat` runs of each run's max.
bool probe(const Options& opt, Config c, long long n, double& max_ms, std::string& error)
{
  c.candidates = n;
  std::vector<double> maxima;
  for (int rep = 0; rep < opt.repeat; ++rep) {
    WorkerResult r;
    if (!run_child(c, opt.cycles, r)) {
      error = r.error;
      return false;
    }
    maxima.push_back(quantile(r.cycle_ms, 1.0));
  }
  max_ms = quantile(maxima, 0.5);
  return true;
}

int run_budget(const Options& opt, const std::string& self)
{
  std::fprintf(stderr, "# frenet_bench budget sweep, %s\n", machine_line().c_str());
  std::string error;
  const std::vector<Config> configs = expand(opt, 4000, self, error);
  if (configs.empty()) {
    std::fprintf(stderr, "frenet_bench: %s\n", error.c_str());
    return 2;
  }
  const long long step = 1000;
  for (const Config& c : configs) {
    std::vector<std::pair<long long, double>> probes;
    auto within = [&](long long n, bool& ok) {
      double mx = 0.0;
      if (!probe(opt, c, n, mx, error)) return false;
      probes.emplace_back(n, mx);
      ok = mx <= opt.budget_ms;
      return true;
    };
    bool ok = false;
    long long best = 0;
    if (!within(4000, ok)) {
      std::fprintf(stderr, "frenet_bench: %s\n", error.c_str());
      return 1;
    }
    if (ok) {
      // Bisection over the 1,000-candidate grid: lo passes, hi fails (or is past the bound).
      long long lo = 4, hi = 401;
      while (hi - lo > 1) {
        const long long mid = (lo + hi) / 2;
        if (!within(mid * step, ok)) {
          std::fprintf(stderr, "frenet_bench: %s\n", error.c_str());
          return 1;
        }
        (ok ? lo : hi) = mid;
      }
      best = lo * step;
    }
    std::sort(probes.begin(), probes.end());
    if (opt.json) {
      std::printf("{\"variant\":\"%s\",\"target\":\"%s\",\"clusters\":%d,\"wait\":\"%s\","
                  "\"cores_per_cluster\":%d,\"cycles\":%d,\"repeat\":%d,\"budget_ms\":%.3f,\"max_admissible\":%lld,"
                  "\"probes\":[",
                  c.variant.c_str(), c.target.c_str(), c.clusters, c.wait.c_str(),
                  opt.cores_per_cluster, opt.cycles, opt.repeat, opt.budget_ms, best);
      for (size_t i = 0; i < probes.size(); ++i) {
        std::printf("%s[%lld,%.4f]", i ? "," : "", probes[i].first, probes[i].second);
      }
      std::printf("]}\n");
    } else {
      std::printf("%-12s %-22s clusters=%d wait=%-5s max_admissible %lld within %.1f ms (probes:",
                  c.variant.c_str(), c.target.c_str(), c.clusters, c.wait.c_str(), best,
                  opt.budget_ms);
      for (const auto& p : probes) std::printf(" %lld:%.1f", p.first, p.second);
      std::printf(")\n");
    }
    std::fflush(stdout);
  }
  std::fprintf(stderr, "# end, %s\n", machine_line().c_str());
  return 0;
}

int usage(const std::string& message)
{
  if (!message.empty()) std::fprintf(stderr, "frenet_bench: %s\n", message.c_str());
  std::fputs(k_usage, stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc == 5 && std::strcmp(argv[1], "--worker") == 0) {
    long long n = 0;
    long long k = 0;
    if (!parse_ll(argv[3], n) || !parse_ll(argv[4], k) || k <= 0) return 2;
    return run_worker(argv[2], n, static_cast<int>(k));
  }
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    const std::string value = has_value ? argv[i + 1] : "";
    long long n = 0;
    if (arg == "--json") {
      opt.json = true;
      continue;
    }
    if (!has_value) return usage("missing value after " + arg);
    ++i;
    if (arg == "--variants") {
      opt.variants = split(value);
    } else if (arg == "--candidates") {
      opt.candidates.clear();
      for (const std::string& p : split(value)) {
        if (!parse_ll(p, n) || frenet::lateral_count_for_candidates(n) == 0) {
          return usage("--candidates must be 4000 + k*1000, at most 400000");
        }
        opt.candidates.push_back(n);
      }
    } else if (arg == "--cycles" && parse_ll(value, n) && n > 0) {
      opt.cycles = static_cast<int>(n);
    } else if (arg == "--repeat" && parse_ll(value, n) && n > 0) {
      opt.repeat = static_cast<int>(n);
    } else if (arg == "--clusters") {
      opt.clusters.clear();
      for (const std::string& p : split(value)) {
        if (!parse_ll(p, n) || n < 1) return usage("--clusters takes counts >= 1");
        opt.clusters.push_back(static_cast<int>(n));
      }
    } else if (arg == "--wait") {
      opt.waits = split(value);
      for (const std::string& w : opt.waits) {
        if (w != "block" && w != "poll") return usage("--wait takes block and/or poll");
      }
    } else if (arg == "--target" && (value == "pocl-cpu" || value == "kalray-mppa-coolidge2")) {
      opt.target = value;
    } else if (arg == "--cores-per-cluster" && parse_ll(value, n) && n >= 0) {
      opt.cores_per_cluster = static_cast<int>(n);
      g_cores_per_cluster = opt.cores_per_cluster;
    } else if (arg == "--budget-ms") {
      char* end = nullptr;
      opt.budget_ms = std::strtod(value.c_str(), &end);
      if (!end || *end != '\0' || !(opt.budget_ms > 0.0)) return usage("bad --budget-ms");
    } else {
      return usage("bad argument '" + arg + " " + value + "'");
    }
  }
  const std::string self = self_path();
  if (self.empty()) return usage("cannot find this executable (/proc/self/exe)");
  return opt.budget_ms > 0.0 ? run_budget(opt, self) : run_latency(opt, self);
}
