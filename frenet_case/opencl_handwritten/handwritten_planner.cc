#include "handwritten_planner.h"

#define CL_TARGET_OPENCL_VERSION 120
#include <CL/cl.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

#include "frenet_candidates_cl.h"  // k_frenet_candidates_cl: the kernel source, embedded at build time

namespace frenet {
namespace {

double g_last_kernel_ms = -1.0;  // handwritten_last_kernel_ms(); one planner per process in practice

enum class WaitMode { block, poll };

constexpr double k_infinity = std::numeric_limits<double>::infinity();

std::string env_or(const char* name, const char* fallback)
{
  const char* value = std::getenv(name);
  return value && *value ? value : fallback;
}

std::string cl_error(const char* what, cl_int code)
{
  return std::string(what) + " failed (OpenCL error " + std::to_string(code) + ")";
}

// One sub-device (or the whole device) with its queue and its share of the candidates.
struct Cluster {
  cl_device_id device = nullptr;
  cl_command_queue queue = nullptr;
  cl_kernel kernel = nullptr;
};

class HandwrittenPlanner final : public Planner {
 public:
  ~HandwrittenPlanner() override { release(); }

  bool init(std::string& error)
  {
    cl_platform_id platform = nullptr;
    cl_device_id device = nullptr;
    if (!pick_device(platform, device, error)) return false;
    char extensions[4096] = {0};
    clGetDeviceInfo(device, CL_DEVICE_EXTENSIONS, sizeof extensions - 1, extensions, nullptr);
    if (!std::strstr(extensions, "cl_khr_fp64")) {
      error = "the OpenCL device has no cl_khr_fp64";
      return false;
    }
    const int clusters = std::max(1, std::atoi(env_or("GC2CL_CLUSTERS", "1").c_str()));
    std::vector<cl_device_id> devices;
    if (clusters > 1) {
      cl_uint units = 0;
      clGetDeviceInfo(device, CL_DEVICE_MAX_COMPUTE_UNITS, sizeof units, &units, nullptr);
      const cl_device_partition_property props[] = {
          CL_DEVICE_PARTITION_EQUALLY,
          static_cast<cl_device_partition_property>(std::max<cl_uint>(1, units / clusters)), 0};
      std::vector<cl_device_id> subs(static_cast<size_t>(clusters));
      cl_uint made = 0;
      const cl_int rc = clCreateSubDevices(device, props, static_cast<cl_uint>(clusters),
                                           subs.data(), &made);
      if (rc != CL_SUCCESS || made == 0) {
        error = cl_error("clCreateSubDevices", rc);
        return false;
      }
      subs.resize(std::min<cl_uint>(made, static_cast<cl_uint>(clusters)));
      m_sub_devices = subs;
      devices = subs;
    } else {
      devices.push_back(device);
    }
    cl_int rc = CL_SUCCESS;
    const cl_context_properties ctx_props[] = {
        CL_CONTEXT_PLATFORM, reinterpret_cast<cl_context_properties>(platform), 0};
    m_context = clCreateContext(ctx_props, static_cast<cl_uint>(devices.size()), devices.data(),
                                nullptr, nullptr, &rc);
    if (rc != CL_SUCCESS) {
      error = cl_error("clCreateContext", rc);
      return false;
    }
    std::string source_text = k_frenet_candidates_cl;
    const std::string source_file = env_or("FRENET_CL_SOURCE", "");
    if (!source_file.empty()) {
      std::ifstream in(source_file);
      if (!in) {
        error = "cannot read FRENET_CL_SOURCE " + source_file;
        return false;
      }
      source_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const char* source = source_text.c_str();
    m_program = clCreateProgramWithSource(m_context, 1, &source, nullptr, &rc);
    if (rc != CL_SUCCESS) {
      error = cl_error("clCreateProgramWithSource", rc);
      return false;
    }
    std::string options = "-cl-std=CL1.2";
    if (env_or("FRENET_CL_FP_CONTRACT", "off") == "off") options += " -DFRENET_FP_CONTRACT_OFF";
    options += " " + env_or("FRENET_CL_BUILD_OPTIONS", "");
    rc = clBuildProgram(m_program, static_cast<cl_uint>(devices.size()), devices.data(),
                        options.c_str(), nullptr, nullptr);
    if (rc != CL_SUCCESS) {
      size_t size = 0;
      clGetProgramBuildInfo(m_program, devices[0], CL_PROGRAM_BUILD_LOG, 0, nullptr, &size);
      std::string log(size, '\0');
      clGetProgramBuildInfo(m_program, devices[0], CL_PROGRAM_BUILD_LOG, size, &log[0], nullptr);
      error = cl_error("clBuildProgram", rc) + "\n" + log;
      return false;
    }
    for (cl_device_id dev : devices) {
      Cluster cluster;
      cluster.device = dev;
      m_profile = env_or("GC2CL_PROFILE", "") == "1";
      cluster.queue = clCreateCommandQueue(
          m_context, dev, m_profile ? CL_QUEUE_PROFILING_ENABLE : 0, &rc);
      if (rc != CL_SUCCESS) {
        error = cl_error("clCreateCommandQueue", rc);
        return false;
      }
      cluster.kernel = clCreateKernel(m_program, "frenet_candidates", &rc);
      if (rc != CL_SUCCESS) {
        error = cl_error("clCreateKernel", rc);
        return false;
      }
      m_clusters.push_back(cluster);
    }
    m_wait = env_or("GC2CL_WAIT", "block") == "poll" ? WaitMode::poll : WaitMode::block;
    m_local_size = static_cast<size_t>(std::atol(env_or("FRENET_CL_LOCAL_SIZE", "0").c_str()));

    // The read-only scenario data goes to the device once.
    const Scenario& sc = fot_scenario();
    double obstacles[3 * k_num_obstacles];
    for (int o = 0; o < k_num_obstacles; ++o) {
      const double r_sum = sc.obstacles[o + 16] + sc.r_robot;
      obstacles[o] = sc.obstacles[o];
      obstacles[o + 8] = sc.obstacles[o + 8];
      obstacles[o + 16] = r_sum * r_sum;
    }
    const cl_mem_flags ro = CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR;
    m_knots = clCreateBuffer(m_context, ro, sizeof sc.knots, const_cast<double*>(sc.knots), &rc);
    if (rc == CL_SUCCESS) {
      m_coef = clCreateBuffer(m_context, ro, sizeof sc.coef, const_cast<double*>(sc.coef), &rc);
    }
    if (rc == CL_SUCCESS) {
      m_obstacles = clCreateBuffer(m_context, ro, sizeof obstacles, obstacles, &rc);
    }
    if (rc != CL_SUCCESS) {
      error = cl_error("clCreateBuffer", rc);
      return false;
    }
    return true;
  }

  bool plan(const State& st, int n_d, CycleOutput& out, std::string& error) override
  {
    const int n_cand = n_d * k_num_horizons * k_num_speeds;
    if (n_cand <= 0 || n_cand > k_max_candidates) {
      error = "candidate count out of range";
      return false;
    }
    if (!ensure_outputs(static_cast<size_t>(n_cand), error)) return false;
    out.cost.resize(static_cast<size_t>(n_cand));
    out.feasible.resize(static_cast<size_t>(n_cand));

    const Scenario& sc = fot_scenario();
    const double scalars[16] = {st.s,     st.v,     st.a,     st.d,     st.dd,   st.ddd,
                                lateral_min(n_d),   sc.v_ref, sc.v_max, sc.a_max, sc.k_max,
                                sc.k_j,   sc.k_t,   sc.k_d,   sc.k_lat, sc.k_lon};
    const size_t parts = m_clusters.size();
    size_t share = (static_cast<size_t>(n_cand) + parts - 1) / parts;
    if (m_local_size > 0) share = (share + m_local_size - 1) / m_local_size * m_local_size;
    std::vector<cl_event> reads;
    std::vector<cl_event> kernels;
    for (size_t p = 0; p < parts; ++p) {
      const size_t begin = p * share;
      const size_t end = std::min(static_cast<size_t>(n_cand), begin + share);
      if (begin >= end) break;
      Cluster& cl = m_clusters[p];
      cl_int rc = CL_SUCCESS;
      for (cl_uint a = 0; a < 16; ++a) rc |= clSetKernelArg(cl.kernel, a, sizeof(double), &scalars[a]);
      rc |= clSetKernelArg(cl.kernel, 16, sizeof(int), &n_cand);
      rc |= clSetKernelArg(cl.kernel, 17, sizeof(cl_mem), &m_knots);
      rc |= clSetKernelArg(cl.kernel, 18, sizeof(cl_mem), &m_coef);
      rc |= clSetKernelArg(cl.kernel, 19, sizeof(cl_mem), &m_obstacles);
      rc |= clSetKernelArg(cl.kernel, 20, sizeof(cl_mem), &m_cost);
      if (rc != CL_SUCCESS) {
        error = cl_error("clSetKernelArg", rc);
        return false;
      }
      size_t count = end - begin;
      const size_t* local = nullptr;
      if (m_local_size > 0) {
        count = (count + m_local_size - 1) / m_local_size * m_local_size;
        local = &m_local_size;
      }
      cl_event kernel_done = nullptr;
      rc = clEnqueueNDRangeKernel(cl.queue, cl.kernel, 1, &begin, &count, local, 0, nullptr,
                                  m_profile ? &kernel_done : nullptr);
      if (kernel_done) kernels.push_back(kernel_done);
      if (rc != CL_SUCCESS) {
        error = cl_error("clEnqueueNDRangeKernel", rc);
        return false;
      }
      cl_event done = nullptr;
      rc = clEnqueueReadBuffer(cl.queue, m_cost, CL_FALSE, begin * sizeof(double),
                               (end - begin) * sizeof(double), &out.cost[begin], 0, nullptr,
                               &done);
      if (rc != CL_SUCCESS) {
        error = cl_error("clEnqueueReadBuffer", rc);
        return false;
      }
      clFlush(cl.queue);
      reads.push_back(done);
    }
    const bool waited = wait_all(reads, error);
    for (cl_event e : reads) clReleaseEvent(e);
    if (m_profile) {
      // Device time of the kernel: first start to last end over the sub-devices.
      cl_ulong first = ~cl_ulong{0};
      cl_ulong last = 0;
      for (cl_event e : kernels) {
        cl_ulong start = 0;
        cl_ulong end = 0;
        clGetEventProfilingInfo(e, CL_PROFILING_COMMAND_START, sizeof start, &start, nullptr);
        clGetEventProfilingInfo(e, CL_PROFILING_COMMAND_END, sizeof end, &end, nullptr);
        first = std::min(first, start);
        last = std::max(last, end);
      }
      g_last_kernel_ms = kernels.empty() ? 0.0 : 1e-6 * static_cast<double>(last - first);
    }
    for (cl_event e : kernels) clReleaseEvent(e);
    if (!waited) return false;

    // Feasible <=> finite cost. Argmin over feasible candidates, ties to the smallest index.
    int winner = -1;
    int n_feasible = 0;
    double best = 0.0;
    for (int c = 0; c < n_cand; ++c) {
      const double cost = out.cost[static_cast<size_t>(c)];
      const bool ok = cost < k_infinity;
      out.feasible[static_cast<size_t>(c)] = ok;
      if (!ok) continue;
      ++n_feasible;
      if (winner < 0 || cost < best) {
        best = cost;
        winner = c;
      }
    }
    out.winner = winner;
    out.n_feasible = n_feasible;
    out.next = winner >= 0 ? next_state(st, winner, n_d, sc) : st;
    return true;
  }

 private:
  bool pick_device(cl_platform_id& platform, cl_device_id& device, std::string& error)
  {
    cl_uint count = 0;
    if (clGetPlatformIDs(0, nullptr, &count) != CL_SUCCESS || count == 0) {
      error = "no OpenCL platform";
      return false;
    }
    std::vector<cl_platform_id> platforms(count);
    clGetPlatformIDs(count, platforms.data(), nullptr);
    const std::string want = env_or("GC2CL_PLATFORM", "");
    const cl_uint device_index = static_cast<cl_uint>(std::atoi(env_or("GC2CL_DEVICE", "0").c_str()));
    for (cl_uint p = 0; p < count; ++p) {
      char name[256] = {0};
      clGetPlatformInfo(platforms[p], CL_PLATFORM_NAME, sizeof name - 1, name, nullptr);
      if (!want.empty()) {
        const bool is_index = want.find_first_not_of("0123456789") == std::string::npos;
        if (is_index ? std::to_string(p) != want : std::strstr(name, want.c_str()) == nullptr) {
          continue;
        }
      }
      cl_uint n_dev = 0;
      if (clGetDeviceIDs(platforms[p], CL_DEVICE_TYPE_ALL, 0, nullptr, &n_dev) != CL_SUCCESS ||
          n_dev <= device_index) {
        continue;
      }
      std::vector<cl_device_id> devs(n_dev);
      clGetDeviceIDs(platforms[p], CL_DEVICE_TYPE_ALL, n_dev, devs.data(), nullptr);
      platform = platforms[p];
      device = devs[device_index];
      return true;
    }
    error = "no OpenCL device matches GC2CL_PLATFORM/GC2CL_DEVICE";
    return false;
  }

  bool ensure_outputs(size_t n_cand, std::string& error)
  {
    if (n_cand <= m_capacity) return true;
    if (m_cost) clReleaseMemObject(m_cost);
    cl_int rc = CL_SUCCESS;
    m_cost = clCreateBuffer(m_context, CL_MEM_WRITE_ONLY, n_cand * sizeof(double), nullptr, &rc);
    if (rc != CL_SUCCESS) {
      error = cl_error("clCreateBuffer", rc);
      m_capacity = 0;
      return false;
    }
    m_capacity = n_cand;
    return true;
  }

  bool wait_all(const std::vector<cl_event>& events, std::string& error)
  {
    if (m_wait == WaitMode::block) {
      const cl_int rc = clWaitForEvents(static_cast<cl_uint>(events.size()), events.data());
      if (rc != CL_SUCCESS) error = cl_error("clWaitForEvents", rc);
      return rc == CL_SUCCESS;
    }
    for (cl_event e : events) {
      cl_int status = CL_QUEUED;
      do {
        const cl_int rc = clGetEventInfo(e, CL_EVENT_COMMAND_EXECUTION_STATUS, sizeof status,
                                         &status, nullptr);
        if (rc != CL_SUCCESS) {
          error = cl_error("clGetEventInfo", rc);
          return false;
        }
      } while (status > CL_COMPLETE);
      if (status < 0) {
        error = cl_error("command", status);
        return false;
      }
    }
    return true;
  }

  void release()
  {
    for (Cluster& cl : m_clusters) {
      if (cl.kernel) clReleaseKernel(cl.kernel);
      if (cl.queue) clReleaseCommandQueue(cl.queue);
    }
    for (cl_mem mem : {m_knots, m_coef, m_obstacles, m_cost}) {
      if (mem) clReleaseMemObject(mem);
    }
    if (m_program) clReleaseProgram(m_program);
    if (m_context) clReleaseContext(m_context);
    for (cl_device_id dev : m_sub_devices) clReleaseDevice(dev);
  }

  cl_context m_context = nullptr;
  cl_program m_program = nullptr;
  std::vector<cl_device_id> m_sub_devices;
  std::vector<Cluster> m_clusters;
  cl_mem m_knots = nullptr;
  cl_mem m_coef = nullptr;
  cl_mem m_obstacles = nullptr;
  cl_mem m_cost = nullptr;
  size_t m_capacity = 0;
  size_t m_local_size = 0;
  bool m_profile = false;
  WaitMode m_wait = WaitMode::block;
};

}  // namespace

double handwritten_last_kernel_ms() { return g_last_kernel_ms; }

std::unique_ptr<Planner> make_handwritten_planner(std::string& error)
{
  auto planner = std::make_unique<HandwrittenPlanner>();
  if (!planner->init(error)) return nullptr;
  return planner;
}

}  // namespace frenet
