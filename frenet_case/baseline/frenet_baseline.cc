//
// File: frenet_baseline.cc
//
// Embedded Coder version               : 24.1
// C/C++ source code generated on       : 13-Dec-2026 09:14:02
//

// Include Files
#include "frenet_baseline.h"
#include <cmath>
#include <limits>

// Function Definitions
//
// Arguments    : see frenet_baseline.h
// Return Type  : void
//
void frenet_baseline(real_T s0, real_T v0, real_T a0, real_T d0, real_T dd0,
                     real_T ddd0, real_T nD, const real_T knots[13], const
                     real_T coef[96], const real_T obstacles[24], real_T R_ROBOT,
                     real_T V_MAX, real_T A_MAX, real_T K_MAX, real_T K_J, real_T
                     K_T, real_T K_D, real_T K_LAT, real_T K_LON, real_T V_REF,
                     real_T cost_data[], int32_T cost_size[1], boolean_T
                     feasible_data[], int32_T feasible_size[1], real_T *winner,
                     real_T *nFeasible, real_T nextState[6])
{
  real_T X[26];
  real_T Y[26];
  real_T ds[26];
  real_T obsR2[8];
  real_T theta[26];
  real_T a2;
  real_T b2;
  real_T best;
  real_T dMin;
  int32_T nCand;

  //  Frenet-frame trajectory planner (FOT-4000), one planning cycle.
  for (int32_T o{0}; o < 8; o++) {
    real_T rSum;
    rSum = obstacles[o + 16] + R_ROBOT;
    obsR2[o] = rSum * rSum;
  }

  nCand = static_cast<int32_T>(nD * 100.0);
  dMin = -5.0 - 1.25 * ((nD - 40.0) / 10.0);
  cost_size[0] = nCand;
  feasible_size[0] = nCand;
  a2 = ddd0 / 2.0;
  b2 = a0 / 2.0;
  *winner = 0.0;
  *nFeasible = 0.0;
  best = 0.0;
  for (int32_T c{0}; c < nCand; c++) {
    real_T D;
    real_T Jp;
    real_T Js;
    real_T T;
    real_T T2;
    real_T T3;
    real_T V;
    real_T a3;
    real_T a4;
    real_T a5;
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
    int32_T iD;
    int32_T iT;
    int32_T iV;
    int32_T n;
    boolean_T ok;

    //  Candidate c = (iD*N_T + iT)*N_V + iV: lateral offset outermost.
    iD = c / 100;
    iT = c / 10 - iD * 10;
    iV = c - c / 10 * 10;
    D = dMin + 0.25 * static_cast<real_T>(iD);
    T = static_cast<real_T>(iT + 16) * 0.25;
    V = V_REF + static_cast<real_T>(iV - 5);
    N = iT + 17;

    //  Lateral quintic, closed form of the end-condition system.
    T2 = T * T;
    T3 = T2 * T;
    h = D - ((d0 + dd0 * T) + a2 * T2);
    h1 = -(dd0 + 2.0 * a2 * T);
    h2 = -2.0 * a2;
    a3 = ((10.0 * h - 4.0 * h1 * T) + 0.5 * h2 * T2) / T3;
    a4 = ((-15.0 * h + 7.0 * h1 * T) - h2 * T2) / (T3 * T);
    a5 = ((6.0 * h - 3.0 * h1 * T) + 0.5 * h2 * T2) / (T3 * T * T);

    //  Longitudinal quartic (velocity keeping).
    g1 = (V - v0) - 2.0 * b2 * T;
    g2 = -2.0 * b2;
    b3 = g1 / T2 - g2 / (3.0 * T);
    b4 = -g1 / (2.0 * T3) + g2 / (4.0 * T2);
    ok = true;
    Jp = 0.0;
    Js = 0.0;
    dEnd = 0.0;
    sdEnd = 0.0;
    n = 0;
    while (ok && (n < N)) {
      real_T d;
      real_T d3;
      real_T dx;
      real_T dy;
      real_T psi;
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
      if ((sd > V_MAX) || (std::abs(sdd) > A_MAX) || (s > knots[12])) {
        ok = false;
      } else {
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
          if (s < knots[mid]) {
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

        u = s - knots[m];
        xr = coef[m] + u * (coef[m + 12] + u * (coef[m + 24] + u * coef[m + 36]));
        yr = coef[m + 48] + u * (coef[m + 60] + u * (coef[m + 72] + u * coef[m +
          84]));
        dx = coef[m + 12] + u * (2.0 * coef[m + 24] + u * (3.0 * coef[m + 36]));
        dy = coef[m + 60] + u * (2.0 * coef[m + 72] + u * (3.0 * coef[m + 84]));
        psi = std::atan2(dy, dx);
        X[n] = xr - d * std::sin(psi);
        Y[n] = yr + d * std::cos(psi);
        for (int32_T o{0}; o < 8; o++) {
          real_T ex;
          real_T ey;
          ex = X[n] - obstacles[o];
          ey = Y[n] - obstacles[o + 8];
          if (ex * ex + ey * ey <= obsR2[o]) {
            ok = false;
          }
        }

        n++;
      }
    }

    if (ok) {
      //  Headings and arc lengths between consecutive samples.
      for (n = 0; n <= N - 2; n++) {
        real_T ex;
        real_T ey;
        ex = X[n + 1] - X[n];
        ey = Y[n + 1] - Y[n];
        theta[n] = std::atan2(ey, ex);
        ds[n] = std::hypot(ex, ey);
      }

      theta[N - 1] = theta[N - 2];
      ds[N - 1] = ds[N - 2];

      //  Curvature, heading difference wrapped into (-pi, pi].
      n = 0;
      while (ok && (n <= N - 2)) {
        real_T dth;
        dth = theta[n + 1] - theta[n];
        while (dth > 3.1415926535897931) {
          dth -= 6.2831853071795862;
        }

        while (dth <= -3.1415926535897931) {
          dth += 6.2831853071795862;
        }

        if (std::abs(dth / ds[n]) > K_MAX) {
          ok = false;
        }

        n++;
      }
    }

    feasible_data[c] = ok;
    if (ok) {
      real_T J;
      J = K_LAT * ((K_J * Jp + K_T * T) + K_D * (dEnd * dEnd)) + K_LON * ((K_J *
        Js + K_T * T) + K_D * ((V_REF - sdEnd) * (V_REF - sdEnd)));
      cost_data[c] = J;

      //  Selection: argmin, ties to the smallest index (strict "<").
      (*nFeasible)++;
      if ((*winner == 0.0) || (J < best)) {
        best = J;
        *winner = static_cast<real_T>(c) + 1.0;
      }
    } else {
      cost_data[c] = std::numeric_limits<real_T>::infinity();
    }
  }

  //  Next state: the winner's polynomials at t = dt.
  if (*winner > 0.0) {
    real_T D;
    real_T T;
    real_T T2;
    real_T T3;
    real_T V;
    real_T a3;
    real_T a4;
    real_T a5;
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
    T2 = T * T;
    T3 = T2 * T;
    h = D - ((d0 + dd0 * T) + a2 * T2);
    h1 = -(dd0 + 2.0 * a2 * T);
    h2 = -2.0 * a2;
    a3 = ((10.0 * h - 4.0 * h1 * T) + 0.5 * h2 * T2) / T3;
    a4 = ((-15.0 * h + 7.0 * h1 * T) - h2 * T2) / (T3 * T);
    a5 = ((6.0 * h - 3.0 * h1 * T) + 0.5 * h2 * T2) / (T3 * T * T);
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
}

//
// File trailer for frenet_baseline.cc
//
// [EOF]
//
