// The Simulink variant: the planner as a Simulink model's MATLAB Function block, exported with the
// ERT target (simulink_export/) and translated by gc2cl. One cycle sets the root inports
// (frenet_model_U), steps the model and reads the root outports (frenet_model_Y), as a model
// around the block does every 100 ms. Compiled into the frenet_translated_simulink library.
#include <cstring>
#include <memory>
#include <string>

#define CL_TARGET_OPENCL_VERSION 120
#include <CL/cl.h>

#include "entry_point_planner.h"
#include "frenet_model.h"
#include "opencl_helper.h"

namespace frenet {
namespace {

// frenet_planner()'s signature over the model's inports and outports.
void step_model(double s0, double v0, double a0, double d0, double dd0, double ddd0, double nD,
                const double* knots, const double* coef, const double* obstacles, double R_ROBOT,
                double V_MAX, double A_MAX, double K_MAX, double K_J, double K_T, double K_D,
                double K_LAT, double K_LON, double V_REF, double* cost_data, int* cost_size,
                bool* feasible_data, int* feasible_size, double* winner, double* nFeasible,
                double* nextState)
{
  ExtU_frenet_model_T& u = frenet_model_U;
  u.s0 = s0;
  u.v0 = v0;
  u.a0 = a0;
  u.d0 = d0;
  u.dd0 = dd0;
  u.ddd0 = ddd0;
  u.nD = nD;
  std::memcpy(u.knots, knots, sizeof u.knots);
  std::memcpy(u.coef, coef, sizeof u.coef);
  std::memcpy(u.obstacles, obstacles, sizeof u.obstacles);
  u.R_ROBOT = R_ROBOT;
  u.V_MAX = V_MAX;
  u.A_MAX = A_MAX;
  u.K_MAX = K_MAX;
  u.K_J = K_J;
  u.K_T = K_T;
  u.K_D = K_D;
  u.K_LAT = K_LAT;
  u.K_LON = K_LON;
  u.V_REF = V_REF;
  frenet_model_step();
  const ExtY_frenet_model_T& y = frenet_model_Y;
  *cost_size = y.cost_size;
  *feasible_size = y.feasible_size;
  std::memcpy(cost_data, y.cost, sizeof(double) * static_cast<size_t>(y.cost_size));
  std::memcpy(feasible_data, y.feasible, sizeof(bool) * static_cast<size_t>(y.feasible_size));
  *winner = y.winner;
  *nFeasible = y.nFeasible;
  std::memcpy(nextState, y.nextState, sizeof y.nextState);
}

// The model's error status and the runtime's last error, after each step.
bool step_clear(std::string& error)
{
  if (rtmGetErrorStatus(frenet_model_M) != nullptr) {
    error = std::string("Simulink model: ") + rtmGetErrorStatus(frenet_model_M);
    return false;
  }
  const cudaError_t code = cudaGetLastError();
  if (code == cudaSuccess) return true;
  error = std::string("Simulink model step: ") + cudaGetErrorName(code) + ": " +
          cudaGetErrorString(code);
  return false;
}

}  // namespace

std::unique_ptr<Planner> make_simulink_planner(std::string& error)
{
  cl_uint platforms = 0;
  if (clGetPlatformIDs(0, nullptr, &platforms) != CL_SUCCESS || platforms == 0) {
    error = "no OpenCL platform";
    return nullptr;
  }
  frenet_model_initialize();
  return make_entry_point_planner(&step_model, &frenet_model_terminate, &step_clear);
}

}  // namespace frenet
