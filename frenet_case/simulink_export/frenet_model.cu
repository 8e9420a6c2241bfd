//
// File: frenet_model.cu
//
// Code generated for Simulink model 'frenet_model'.
//
// Model version                  : 1.4
// Simulink Coder version         : 25.2 (R2025b) 28-Jul-2025
// C/C++ source code generated on : Fri Dec 25 10:00:00 2026
//
// Target selection: ert.tlc
// Embedded hardware selection: ARM Compatible->ARM 64-bit (LP64)
// Code generation objectives: Unspecified
// Validation result: Not run
//
#include "frenet_model.h"
#include "rtwtypes.h"
#include "frenet_model_types.h"
#include <cmath>
#include "MWCudaDimUtility.hpp"
#include "MWLaunchParametersUtilities.hpp"

extern "C"
{

#include "rt_nonfinite.h"

}

// Block states (default storage)
DW_frenet_model_T frenet_model_DW;

// External inputs (root inport signals with default storage)
ExtU_frenet_model_T frenet_model_U;

// External outputs (root outports fed by signals with default storage)
ExtY_frenet_model_T frenet_model_Y;

// Real-time model
RT_MODEL_frenet_model_T frenet_model_M_{ };

RT_MODEL_frenet_model_T *const frenet_model_M{ &frenet_model_M_ };

static __global__ void frenet_model_kernel1(const real_T R_ROBOT, const real_T
  obstacles[24], real_T obsR2[8]);
static __global__ void frenet_model_kernel2(const real_T s0, const real_T v0,
  const real_T a0, const real_T d0, const real_T dd0, const real_T ddd0, const
  real_T dMin, const real_T V_REF, const real_T V_MAX, const real_T A_MAX, const
  real_T K_MAX, const real_T K_J, const real_T K_T, const real_T K_D, const
  real_T K_LAT, const real_T K_LON, const real_T knots[13], const real_T coef[96],
  const real_T obstacles[24], const real_T obsR2[8], const int32_T nCand,
  emxArray_real_T_frenet_model_T cost, emxArray_boolean_T_frenet_mod_T feasible);

static __global__ __launch_bounds__(32, 1) void
    frenet_model_kernel1(const real_T R_ROBOT, const real_T obstacles[24],
                           real_T obsR2[8])
{
  int32_T o;
  o = static_cast<int32_T>(mwGetGlobalThreadIndex());
  if (o < 8) {
    real_T rSum;

    //  Collision threshold per obstacle, compared against squared distances.
    rSum = obstacles[o + 16] + R_ROBOT;
    obsR2[o] = rSum * rSum;
  }
}

//
// Arguments    : dim3 blockArg
//                dim3 gridArg
//                const real_T s0
//                const real_T v0
//                const real_T a0
//                const real_T d0
//                const real_T dd0
//                const real_T ddd0
//                const real_T dMin
//                const real_T V_REF
//                const real_T V_MAX
//                const real_T A_MAX
//                const real_T K_MAX
//                const real_T K_J
//                const real_T K_T
//                const real_T K_D
//                const real_T K_LAT
//                const real_T K_LON
//                const real_T knots[13]
//                const real_T coef[96]
//                const real_T obstacles[24]
//                const real_T obsR2[8]
//                const int32_T nCand
//                emxArray_real_T_frenet_model_T cost
//                emxArray_boolean_T_frenet_mod_T feasible
// Return Type  : void
//
static __global__ __launch_bounds__(1024, 1) void
    frenet_model_kernel2(const real_T s0, const real_T v0, const real_T a0,
                           const real_T d0, const real_T dd0, const real_T ddd0,
                           const real_T dMin, const real_T V_REF,
                           const real_T V_MAX, const real_T A_MAX,
                           const real_T K_MAX, const real_T K_J,
                           const real_T K_T, const real_T K_D,
                           const real_T K_LAT, const real_T K_LON,
                           const real_T knots[13], const real_T coef[96],
                           const real_T obstacles[24], const real_T obsR2[8],
                           const int32_T nCand,
                           emxArray_real_T_frenet_model_T cost,
                           emxArray_boolean_T_frenet_mod_T feasible)
{
  uint64_T gStride;
  uint64_T gThreadId;
  gThreadId = mwGetGlobalThreadIndex();
  gStride = mwGetTotalThreadsLaunched();
  for (uint64_T loopIdx{gThreadId}; loopIdx <= static_cast<uint64_T>(nCand - 1);
       loopIdx += gStride) {
    real_T Dl[26];
    real_T S[26];
    real_T X[26];
    real_T Y[26];
    real_T D;
    real_T Jp;
    real_T Js;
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
    real_T dEnd;
    real_T g1;
    real_T g2;
    real_T h;
    real_T h1;
    real_T h2;
    real_T sdEnd;
    int32_T N;
    int32_T c;
    int32_T iD;
    int32_T iT;
    int32_T iV;
    int32_T n;
    boolean_T exitg1;
    boolean_T ok;
    c = static_cast<int32_T>(loopIdx);

    //  Candidate c = (iD*N_T + iT)*N_V + iV: lateral offset outermost, speed innermost.
    iD = c / 100;
    iT = c / 10 - iD * 10;
    iV = c - c / 10 * 10;
    D = dMin + 0.25 * static_cast<real_T>(iD);
    T = static_cast<real_T>(iT + 16) * 0.25;
    V = V_REF + static_cast<real_T>(iV - 5);
    N = iT + 17;

    //  Lateral quintic, closed form of the end-condition system.
    a2 = ddd0 / 2.0;
    T2 = T * T;
    T3 = T2 * T;
    h = D - ((d0 + dd0 * T) + a2 * T2);
    h1 = -(dd0 + 2.0 * a2 * T);
    h2 = -2.0 * a2;
    a3 = ((10.0 * h - 4.0 * h1 * T) + 0.5 * h2 * T2) / T3;
    a4 = ((-15.0 * h + 7.0 * h1 * T) - h2 * T2) / (T3 * T);
    a5 = ((6.0 * h - 3.0 * h1 * T) + 0.5 * h2 * T2) / (T3 * T * T);

    //  Longitudinal quartic (velocity keeping).
    b2 = a0 / 2.0;
    g1 = (V - v0) - 2.0 * b2 * T;
    g2 = -2.0 * b2;
    b3 = g1 / T2 - g2 / (3.0 * T);
    b4 = -g1 / (2.0 * T3) + g2 / (4.0 * T2);

    //  Pass 1, kinematics only (cheap polynomials): speed, acceleration and
    //  off-path limits, jerk sums. Stops at the first violation.
    ok = true;
    Jp = 0.0;
    Js = 0.0;
    dEnd = 0.0;
    sdEnd = 0.0;
    n = 0;
    exitg1 = false;
    while ((!exitg1) && (n <= N - 1)) {
      real_T d;
      real_T d3;
      real_T s;
      real_T s3;
      real_T sd;
      real_T sdd;
      real_T t;
      t = static_cast<real_T>(n) * 0.25;
      d = d0 + t * (dd0 + t * (a2 + t * (a3 + t * (a4 + t * a5))));
      d3 = 6.0 * a3 + t * (24.0 * a4 + t * (60.0 * a5));
      s = s0 + t * (v0 + t * (b2 + t * (b3 + t * b4)));
      sd = v0 + t * (2.0 * b2 + t * (3.0 * b3 + t * (4.0 * b4)));
      sdd = 2.0 * b2 + t * (6.0 * b3 + t * (12.0 * b4));
      s3 = 6.0 * b3 + t * (24.0 * b4);
      Jp += d3 * d3;
      Js += s3 * s3;
      dEnd = d;
      sdEnd = sd;
      S[n] = s;
      Dl[n] = d;
      if ((sd > V_MAX) || (fabs(sdd) > A_MAX) || (s > knots[12])) {
        ok = false;
        exitg1 = true;
      } else {
        n++;
      }
    }

    //  Pass 2, Cartesian samples and collisions, only for kinematically
    //  feasible candidates; the samples after the first collision are skipped.
    if (ok) {
      for (n = 0; n < N; n++) {
        if (ok) {
          real_T dx;
          real_T dy;
          real_T psi;
          real_T u;
          real_T xr;
          real_T yr;
          int32_T hi;
          int32_T lo;
          int32_T m;

          //  Segment lookup: the largest m with knots(m) <= s (bisect right), clamped.
          lo = 0;
          hi = 13;
          while (lo < hi) {
            int32_T mid;
            mid = (lo + hi) / 2;
            if (S[n] < knots[mid]) {
              hi = mid;
            } else {
              lo = mid + 1;
            }
          }

          m = lo - 1;
          if (m < 0) {
            m = 0;
          }

          if (m > 11) {
            m = 11;
          }

          u = S[n] - knots[m];
          xr = coef[m] + u * (coef[m + 12] + u * (coef[m + 24] + u * coef[m + 36]));
          yr = coef[m + 48] + u * (coef[m + 60] + u * (coef[m + 72] + u * coef[m +
            84]));
          dx = coef[m + 12] + u * (2.0 * coef[m + 24] + u * (3.0 * coef[m + 36]));
          dy = coef[m + 60] + u * (2.0 * coef[m + 72] + u * (3.0 * coef[m + 84]));
          psi = atan2(dy, dx);
          X[n] = xr - Dl[n] * sin(psi);
          Y[n] = yr + Dl[n] * cos(psi);
          for (int32_T o{0}; o < 8; o++) {
            real_T ex;
            real_T ey;
            ex = X[n] - obstacles[o];
            ey = Y[n] - obstacles[o + 8];
            if (ex * ex + ey * ey <= obsR2[o]) {
              ok = false;
            }
          }
        }
      }
    }

    //  Pass 3, curvature from headings and arc lengths between consecutive
    //  samples (theta(N) = theta(N-1)), heading difference wrapped into
    //  (-pi, pi]. Only for candidates still feasible; stops at the first excess.
    if (ok) {
      real_T dsPrev;
      real_T thetaPrev;
      thetaPrev = atan2(Y[1] - Y[0], X[1] - X[0]);
      dsPrev = hypot(X[1] - X[0], Y[1] - Y[0]);
      n = 1;
      exitg1 = false;
      while ((!exitg1) && (n <= N - 1)) {
        real_T dsN;
        real_T dth;
        real_T thetaN;
        thetaN = thetaPrev;
        dsN = dsPrev;
        if (n <= N - 2) {
          real_T ex;
          real_T ey;
          ex = X[n + 1] - X[n];
          ey = Y[n + 1] - Y[n];
          thetaN = atan2(ey, ex);
          dsN = hypot(ex, ey);
        }

        dth = thetaN - thetaPrev;
        while (dth > 3.1415926535897931) {
          dth -= 6.2831853071795862;
        }

        while (dth <= -3.1415926535897931) {
          dth += 6.2831853071795862;
        }

        if (fabs(dth / dsPrev) > K_MAX) {
          ok = false;
          exitg1 = true;
        } else {
          thetaPrev = thetaN;
          dsPrev = dsN;
          n++;
        }
      }
    }

    feasible.data[c] = ok;
    cost.data[c] = K_LAT * ((K_J * Jp + K_T * T) + K_D * (dEnd * dEnd)) + K_LON *
      ((K_J * Js + K_T * T) + K_D * ((V_REF - sdEnd) * (V_REF - sdEnd)));
  }
}

// Model step function
void frenet_model_step(void)
{
  dim3 block;
  dim3 grid;
  real_T best;
  real_T dMin;
  real_T nD;
  real_T s0;
  real_T v0;
  real_T a0;
  real_T d0;
  real_T dd0;
  real_T ddd0;
  real_T V_REF;
  int32_T nCand;
  boolean_T validLaunchParams;

  // MATLAB Function: '<Root>/Frenet Planner' incorporates:
  //   Inport: '<Root>/s0' ... '<Root>/V_REF'
  //
  //  Frenet-frame trajectory planner (FOT-4000), one planning cycle.
  //  Candidate grid: nD lateral offsets x 10 horizons x 10 target speeds.
  s0 = frenet_model_U.s0;
  v0 = frenet_model_U.v0;
  a0 = frenet_model_U.a0;
  d0 = frenet_model_U.d0;
  dd0 = frenet_model_U.dd0;
  ddd0 = frenet_model_U.ddd0;
  nD = frenet_model_U.nD;
  V_REF = frenet_model_U.V_REF;
  cudaMemcpy(*frenet_model_DW.gpu_obstacles, &frenet_model_U.obstacles[0],
             192ULL, cudaMemcpyHostToDevice);
  frenet_model_kernel1<<<dim3(1U, 1U, 1U), dim3(32U, 1U, 1U)>>>
    (frenet_model_U.R_ROBOT, *frenet_model_DW.gpu_obstacles,
     *frenet_model_DW.gpu_obsR2);
  nCand = static_cast<int32_T>(nD * 100.0);
  dMin = -5.0 - 1.25 * ((nD - 40.0) / 10.0);
  frenet_model_DW.gpu_cost_size[0] = nCand;
  frenet_model_DW.gpu_feasible_size[0] = nCand;
  frenet_model_Y.cost_size = nCand;
  frenet_model_Y.feasible_size = nCand;
  validLaunchParams = mwGetLaunchParameters1D(static_cast<real_T>(nCand), &grid,
    &block, 1024U, 65535U);
  if (validLaunchParams) {
    cudaMemcpy(*frenet_model_DW.gpu_knots, &frenet_model_U.knots[0], 104ULL,
               cudaMemcpyHostToDevice);
    cudaMemcpy(*frenet_model_DW.gpu_coef, &frenet_model_U.coef[0], 768ULL,
               cudaMemcpyHostToDevice);
    frenet_model_kernel2<<<grid, block>>>(s0, v0, a0, d0, dd0, ddd0, dMin, V_REF,
      frenet_model_U.V_MAX, frenet_model_U.A_MAX, frenet_model_U.K_MAX,
      frenet_model_U.K_J, frenet_model_U.K_T, frenet_model_U.K_D,
      frenet_model_U.K_LAT, frenet_model_U.K_LON, *frenet_model_DW.gpu_knots,
      *frenet_model_DW.gpu_coef, *frenet_model_DW.gpu_obstacles,
      *frenet_model_DW.gpu_obsR2, nCand, frenet_model_DW.gpu_cost,
      frenet_model_DW.gpu_feasible);
  }

  // Outport: '<Root>/cost' and '<Root>/feasible'
  cudaMemcpy(&frenet_model_Y.cost[0], frenet_model_DW.gpu_cost.data,
             static_cast<uint32_T>(nCand) * sizeof(real_T), cudaMemcpyDeviceToHost);
  cudaMemcpy(&frenet_model_Y.feasible[0], frenet_model_DW.gpu_feasible.data,
             static_cast<uint32_T>(nCand) * sizeof(boolean_T),
             cudaMemcpyDeviceToHost);

  //  Selection: argmin of the cost over feasible candidates, ties to the
  //  smallest index (strict "<" in increasing c).
  frenet_model_Y.winner = 0.0;
  frenet_model_Y.nFeasible = 0.0;
  best = 0.0;
  for (int32_T c{0}; c < nCand; c++) {
    if (frenet_model_Y.feasible[c]) {
      frenet_model_Y.nFeasible++;
      if ((frenet_model_Y.winner == 0.0) || (frenet_model_Y.cost[c] < best)) {
        best = frenet_model_Y.cost[c];
        frenet_model_Y.winner = static_cast<real_T>(c) + 1.0;
      }
    }
  }

  //  Next state: the winner's polynomials at t = dt.
  if (frenet_model_Y.winner > 0.0) {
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
    c = static_cast<int32_T>(frenet_model_Y.winner) - 1;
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
    frenet_model_Y.nextState[0] = s0 + 0.25 * (v0 + 0.25 * (b2 + 0.25 * (b3 + 0.25 * b4)));
    frenet_model_Y.nextState[1] = v0 + 0.25 * (2.0 * b2 + 0.25 * (3.0 * b3 + 0.25 * (4.0 * b4)));
    frenet_model_Y.nextState[2] = 2.0 * b2 + 0.25 * (6.0 * b3 + 0.25 * (12.0 * b4));
    frenet_model_Y.nextState[3] = d0 + 0.25 * (dd0 + 0.25 * (a2 + 0.25 * (a3 + 0.25 * (a4 +
      0.25 * a5))));
    frenet_model_Y.nextState[4] = dd0 + 0.25 * (2.0 * a2 + 0.25 * (3.0 * a3 + 0.25 * (4.0 * a4
      + 0.25 * (5.0 * a5))));
    frenet_model_Y.nextState[5] = 2.0 * a2 + 0.25 * (6.0 * a3 + 0.25 * (12.0 * a4 + 0.25 *
      (20.0 * a5)));
  } else {
    frenet_model_Y.nextState[0] = s0;
    frenet_model_Y.nextState[1] = v0;
    frenet_model_Y.nextState[2] = a0;
    frenet_model_Y.nextState[3] = d0;
    frenet_model_Y.nextState[4] = dd0;
    frenet_model_Y.nextState[5] = ddd0;
  }

}

// Model initialize function
void frenet_model_initialize(void)
{
  // Registration code

  // initialize non-finites
  rt_InitInfAndNaN(sizeof(real_T));
  cudaMalloc(&frenet_model_DW.gpu_feasible.data, 400000ULL);
  cudaMalloc(&frenet_model_DW.gpu_cost.data, 3200000ULL);
  frenet_model_DW.gpu_cost.size = &frenet_model_DW.gpu_cost_size[0];
  frenet_model_DW.gpu_cost.allocatedSize = 400000;
  frenet_model_DW.gpu_cost.numDimensions = 1;
  frenet_model_DW.gpu_cost.canFreeData = false;
  frenet_model_DW.gpu_feasible.size = &frenet_model_DW.gpu_feasible_size[0];
  frenet_model_DW.gpu_feasible.allocatedSize = 400000;
  frenet_model_DW.gpu_feasible.numDimensions = 1;
  frenet_model_DW.gpu_feasible.canFreeData = false;
  cudaMalloc(&frenet_model_DW.gpu_obsR2, 64ULL);
  cudaMalloc(&frenet_model_DW.gpu_coef, 768ULL);
  cudaMalloc(&frenet_model_DW.gpu_knots, 104ULL);
  cudaMalloc(&frenet_model_DW.gpu_obstacles, 192ULL);
}

// Model terminate function
void frenet_model_terminate(void)
{
  cudaFree(frenet_model_DW.gpu_feasible.data);
  cudaFree(frenet_model_DW.gpu_cost.data);
  cudaFree(*frenet_model_DW.gpu_obsR2);
  cudaFree(*frenet_model_DW.gpu_coef);
  cudaFree(*frenet_model_DW.gpu_knots);
  cudaFree(*frenet_model_DW.gpu_obstacles);
}

//
// File trailer for generated code.
//
// [EOF]
//
