//
// File: frenet_planner.cu
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

// Include Files
#include "opencl_helper.h"
#include "frenet_planner.h"
#include "frenet_planner_data.h"
#include "frenet_planner_initialize.h"
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include <cmath>

// Function Declarations
static const gc2cl::ProgramRef gc2cl_program{"frenet_planner.cl", nullptr};

/* gc2cl: kernel frenet_planner_kernel1 moved to frenet_planner.cl */

/* gc2cl: kernel frenet_planner_kernel2 moved to frenet_planner.cl */

//
// Arguments    : real_T s0
//                real_T v0
//                real_T a0
//                real_T d0
//                real_T dd0
//                real_T ddd0
//                real_T nD
//                const real_T knots[13]
//                const real_T coef[96]
//                const real_T obstacles[24]
//                real_T R_ROBOT
//                real_T V_MAX
//                real_T A_MAX
//                real_T K_MAX
//                real_T K_J
//                real_T K_T
//                real_T K_D
//                real_T K_LAT
//                real_T K_LON
//                real_T V_REF
//                real_T cost_data[]
//                int32_T cost_size[1]
//                boolean_T feasible_data[]
//                int32_T feasible_size[1]
//                real_T *winner
//                real_T *nFeasible
//                real_T nextState[6]
// Return Type  : void
//
void frenet_planner(real_T s0, real_T v0, real_T a0, real_T d0, real_T dd0,
                    real_T ddd0, real_T nD, const real_T knots[13], const real_T
                    coef[96], const real_T obstacles[24], real_T R_ROBOT, real_T
                    V_MAX, real_T A_MAX, real_T K_MAX, real_T K_J, real_T K_T,
                    real_T K_D, real_T K_LAT, real_T K_LON, real_T V_REF, real_T
                    cost_data[], int32_T cost_size[1], boolean_T feasible_data[],
                    int32_T feasible_size[1], real_T *winner, real_T *nFeasible,
                    real_T nextState[6])
{
  dim3 block;
  dim3 grid;
  real_T (*gpu_cost_data)[400000];
  real_T (*gpu_coef)[96];
  real_T (*gpu_obstacles)[24];
  real_T (*gpu_knots)[13];
  real_T (*gpu_obsR2)[8];
  real_T best;
  real_T dMin;
  int32_T nCand;
  boolean_T (*gpu_feasible_data)[400000];
  boolean_T cost_data_dirtyOnGpu;
  boolean_T feasible_data_dirtyOnGpu;
  boolean_T validLaunchParams;
  if (!isInitialized_frenet_planner) {
    frenet_planner_initialize();
  }

  cudaMalloc(&gpu_feasible_data, 400000ULL);
  cudaMalloc(&gpu_cost_data, 3200000ULL);
  cudaMalloc(&gpu_obsR2, 64ULL);
  cudaMalloc(&gpu_coef, 768ULL);
  cudaMalloc(&gpu_knots, 104ULL);
  cudaMalloc(&gpu_obstacles, 192ULL);
  feasible_data_dirtyOnGpu = false;
  cost_data_dirtyOnGpu = false;

  //  Frenet-frame trajectory planner (FOT-4000), one planning cycle.
  //  Candidate grid: nD lateral offsets x 10 horizons x 10 target speeds.
  cudaMemcpy(*gpu_obstacles, (void *)&obstacles[0], 192ULL,
             cudaMemcpyHostToDevice);
  gc2cl::launch(gc2cl_program, "frenet_planner_kernel1", dim3(1U, 1U, 1U), dim3(32U, 1U, 1U),
      {gc2cl::scalar_arg<real_T>(R_ROBOT), gc2cl::global_arg(*gpu_obstacles),
      gc2cl::global_arg(*gpu_obsR2)});
  nCand = static_cast<int32_T>(nD * 100.0);
  dMin = -5.0 - 1.25 * ((nD - 40.0) / 10.0);
  cost_size[0] = nCand;
  feasible_size[0] = nCand;
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(nCand), &grid,
    &block, 1024U, 65535U);
  if (validLaunchParams) {
    cudaMemcpy(*gpu_knots, (void *)&knots[0], 104ULL, cudaMemcpyHostToDevice);
    cudaMemcpy(*gpu_coef, (void *)&coef[0], 768ULL, cudaMemcpyHostToDevice);
    gc2cl::launch(gc2cl_program, "frenet_planner_kernel2", grid, block,
        {gc2cl::scalar_arg<real_T>(s0), gc2cl::scalar_arg<real_T>(v0),
        gc2cl::scalar_arg<real_T>(a0), gc2cl::scalar_arg<real_T>(d0),
        gc2cl::scalar_arg<real_T>(dd0), gc2cl::scalar_arg<real_T>(ddd0),
        gc2cl::scalar_arg<real_T>(dMin), gc2cl::scalar_arg<real_T>(V_REF),
        gc2cl::scalar_arg<real_T>(V_MAX), gc2cl::scalar_arg<real_T>(A_MAX),
        gc2cl::scalar_arg<real_T>(K_MAX), gc2cl::scalar_arg<real_T>(K_J),
        gc2cl::scalar_arg<real_T>(K_T), gc2cl::scalar_arg<real_T>(K_D),
        gc2cl::scalar_arg<real_T>(K_LAT), gc2cl::scalar_arg<real_T>(K_LON),
        gc2cl::global_arg(*gpu_knots), gc2cl::global_arg(*gpu_coef),
        gc2cl::global_arg(*gpu_obstacles), gc2cl::global_arg(*gpu_obsR2),
        gc2cl::scalar_arg<int32_T>(nCand), gc2cl::global_arg(*gpu_cost_data),
        gc2cl::global_arg(*gpu_feasible_data)});
    feasible_data_dirtyOnGpu = true;
    cost_data_dirtyOnGpu = true;
  }

  //  Selection: argmin of the cost over feasible candidates, ties to the
  //  smallest index (strict "<" in increasing c).
  *winner = 0.0;
  *nFeasible = 0.0;
  best = 0.0;
  for (int32_T c{0}; c < nCand; c++) {
    if (feasible_data_dirtyOnGpu) {
      cudaMemcpy(&feasible_data[0], *gpu_feasible_data, static_cast<uint32_T>
                 (feasible_size[0]) * sizeof(boolean_T), cudaMemcpyDeviceToHost);
      feasible_data_dirtyOnGpu = false;
    }

    if (feasible_data[c]) {
      (*nFeasible)++;
      if (cost_data_dirtyOnGpu) {
        cudaMemcpy(&cost_data[0], *gpu_cost_data, static_cast<uint32_T>
                   (cost_size[0]) * sizeof(real_T), cudaMemcpyDeviceToHost);
        cost_data_dirtyOnGpu = false;
      }

      if ((*winner == 0.0) || (cost_data[c] < best)) {
        best = cost_data[c];
        *winner = static_cast<real_T>(c) + 1.0;
      }
    }
  }

  //  Next state: the winner's polynomials at t = dt.
  if (*winner > 0.0) {
    real_T D;
    real_T T;
    real_T T2;
    real_T T3;
    real_T V;
    real_T a2;
    real_T a3;
    real_T a4;
    real_T a5;
    real_T b2;
    real_T b3;
    real_T b4;
    real_T g1;
    real_T g2;
    real_T h;
    real_T h1;
    real_T h2;
    int32_T c;
    int32_T iD;
    int32_T iT;
    int32_T iV;
    c = static_cast<int32_T>(*winner) - 1;
    iD = c / 100;
    iT = c / 10 - iD * 10;
    iV = c - c / 10 * 10;
    D = dMin + 0.25 * static_cast<real_T>(iD);
    T = static_cast<real_T>(iT + 16) * 0.25;
    V = V_REF + static_cast<real_T>(iV - 5);
    a2 = ddd0 / 2.0;
    T2 = T * T;
    T3 = T2 * T;
    h = D - ((d0 + dd0 * T) + a2 * T2);
    h1 = -(dd0 + 2.0 * a2 * T);
    h2 = -2.0 * a2;
    a3 = ((10.0 * h - 4.0 * h1 * T) + 0.5 * h2 * T2) / T3;
    a4 = ((-15.0 * h + 7.0 * h1 * T) - h2 * T2) / (T3 * T);
    a5 = ((6.0 * h - 3.0 * h1 * T) + 0.5 * h2 * T2) / (T3 * T * T);
    b2 = a0 / 2.0;
    g1 = (V - v0) - 2.0 * b2 * T;
    g2 = -2.0 * b2;
    b3 = g1 / T2 - g2 / (3.0 * T);
    b4 = -g1 / (2.0 * T3) + g2 / (4.0 * T2);
    nextState[0] = s0 + 0.25 * (v0 + 0.25 * (b2 + 0.25 * (b3 + 0.25 * b4)));
    nextState[1] = v0 + 0.25 * (2.0 * b2 + 0.25 * (3.0 * b3 + 0.25 * (4.0 * b4)));
    nextState[2] = 2.0 * b2 + 0.25 * (6.0 * b3 + 0.25 * (12.0 * b4));
    nextState[3] = d0 + 0.25 * (dd0 + 0.25 * (a2 + 0.25 * (a3 + 0.25 * (a4 +
      0.25 * a5))));
    nextState[4] = dd0 + 0.25 * (2.0 * a2 + 0.25 * (3.0 * a3 + 0.25 * (4.0 * a4
      + 0.25 * (5.0 * a5))));
    nextState[5] = 2.0 * a2 + 0.25 * (6.0 * a3 + 0.25 * (12.0 * a4 + 0.25 *
      (20.0 * a5)));
  } else {
    nextState[0] = s0;
    nextState[1] = v0;
    nextState[2] = a0;
    nextState[3] = d0;
    nextState[4] = dd0;
    nextState[5] = ddd0;
  }

  if (cost_data_dirtyOnGpu) {
    cudaMemcpy(&cost_data[0], *gpu_cost_data, static_cast<uint32_T>(cost_size[0])
               * sizeof(real_T), cudaMemcpyDeviceToHost);
  }

  if (feasible_data_dirtyOnGpu) {
    cudaMemcpy(&feasible_data[0], *gpu_feasible_data, static_cast<uint32_T>
               (feasible_size[0]) * sizeof(boolean_T), cudaMemcpyDeviceToHost);
  }

  cudaFree(*gpu_obstacles);
  cudaFree(*gpu_knots);
  cudaFree(*gpu_coef);
  cudaFree(*gpu_obsR2);
  cudaFree(*gpu_cost_data);
  cudaFree(*gpu_feasible_data);
}

//
// File trailer for frenet_planner.cu
//
// [EOF]
//
