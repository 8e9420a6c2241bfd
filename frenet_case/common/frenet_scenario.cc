#include "frenet_scenario.h"

#include <cmath>

namespace frenet {
namespace {

constexpr double k_wx[k_num_knots] = {0, 25, 50, 75, 100, 125, 150, 175, 200, 225, 250, 275, 300};
constexpr double k_wy[k_num_knots] = {0, 2, 5, 6, 4, 0, -4, -6, -5, -2, 0, 1, 0};
constexpr double k_obstacles_xy[k_num_obstacles][2] = {{25, 2},   {45, 7},  {60, 1.5},  {80, 6},
                                                       {100, 8},  {115, 0}, {135, -2}, {160, -1}};

// Natural cubic spline through (s_m, y_m): y = a + b u + c u^2 + e u^3 on segment m. Solves the
// tridiagonal system for c (c_0 = c_12 = 0) with the Thomas algorithm.
void natural_spline(const double* s, const double* y, double* a, double* b, double* c, double* e)
{
  constexpr int n = k_num_knots;
  double h[n - 1];
  for (int m = 0; m < n - 1; ++m) h[m] = s[m + 1] - s[m];
  // Rows 1..n-2: h[m-1] c[m-1] + 2(h[m-1] + h[m]) c[m] + h[m] c[m+1] = rhs[m].
  double diag[n];
  double upper[n];
  double rhs[n];
  double cc[n];
  for (int m = 1; m < n - 1; ++m) {
    diag[m] = 2.0 * (h[m - 1] + h[m]);
    upper[m] = h[m];
    rhs[m] = 3.0 * (y[m + 1] - y[m]) / h[m] - 3.0 * (y[m] - y[m - 1]) / h[m - 1];
  }
  for (int m = 2; m < n - 1; ++m) {
    const double w = h[m - 1] / diag[m - 1];
    diag[m] -= w * upper[m - 1];
    rhs[m] -= w * rhs[m - 1];
  }
  cc[0] = 0.0;
  cc[n - 1] = 0.0;
  for (int m = n - 2; m >= 1; --m) cc[m] = (rhs[m] - upper[m] * cc[m + 1]) / diag[m];
  for (int m = 0; m < n - 1; ++m) {
    a[m] = y[m];
    c[m] = cc[m];
    e[m] = (cc[m + 1] - cc[m]) / (3.0 * h[m]);
    b[m] = (y[m + 1] - y[m]) / h[m] - h[m] * (cc[m + 1] + 2.0 * cc[m]) / 3.0;
  }
}

Scenario make_scenario()
{
  Scenario sc{};
  sc.knots[0] = 0.0;
  for (int m = 1; m < k_num_knots; ++m) {
    sc.knots[m] = sc.knots[m - 1] + std::hypot(k_wx[m] - k_wx[m - 1], k_wy[m] - k_wy[m - 1]);
  }
  constexpr int seg = k_num_segments;
  natural_spline(sc.knots, k_wx, &sc.coef[0], &sc.coef[seg], &sc.coef[2 * seg], &sc.coef[3 * seg]);
  natural_spline(sc.knots, k_wy, &sc.coef[4 * seg], &sc.coef[5 * seg], &sc.coef[6 * seg],
                 &sc.coef[7 * seg]);
  for (int o = 0; o < k_num_obstacles; ++o) {
    sc.obstacles[o] = k_obstacles_xy[o][0];
    sc.obstacles[o + k_num_obstacles] = k_obstacles_xy[o][1];
    sc.obstacles[o + 2 * k_num_obstacles] = 1.0;
  }
  sc.r_robot = 1.0;
  sc.v_max = 13.5;
  sc.a_max = 2.0;
  sc.k_max = 0.05;
  sc.k_j = 0.1;
  sc.k_t = 0.1;
  sc.k_d = 1.0;
  sc.k_lat = 1.0;
  sc.k_lon = 1.0;
  sc.v_ref = 10.0;
  return sc;
}

}  // namespace

const Scenario& fot_scenario()
{
  static const Scenario scenario = make_scenario();
  return scenario;
}

int lateral_count_for_candidates(long long candidates)
{
  if (candidates < 4000 || candidates > k_max_candidates || candidates % 1000 != 0) return 0;
  return static_cast<int>(candidates / (k_num_horizons * k_num_speeds));
}

double lateral_min(int n_d) { return -5.0 - 1.25 * ((n_d - k_base_lateral) / 10); }

State next_state(const State& st, int candidate, int n_d, const Scenario& sc)
{
  // Same operation order as every variant's kernel (spec §2.5).
  const int i_d = candidate / 100;
  const int i_t = candidate / 10 - i_d * 10;
  const int i_v = candidate - candidate / 10 * 10;
  const double big_d = lateral_min(n_d) + 0.25 * static_cast<double>(i_d);
  const double big_t = static_cast<double>(i_t + 16) * 0.25;
  const double big_v = sc.v_ref + static_cast<double>(i_v - 5);
  const double a2 = st.ddd / 2.0;
  const double t2 = big_t * big_t;
  const double t3 = t2 * big_t;
  const double h = big_d - ((st.d + st.dd * big_t) + a2 * t2);
  const double h1 = -(st.dd + 2.0 * a2 * big_t);
  const double h2 = -2.0 * a2;
  const double a3 = ((10.0 * h - 4.0 * h1 * big_t) + 0.5 * h2 * t2) / t3;
  const double a4 = ((-15.0 * h + 7.0 * h1 * big_t) - h2 * t2) / (t3 * big_t);
  const double a5 = ((6.0 * h - 3.0 * h1 * big_t) + 0.5 * h2 * t2) / (t3 * big_t * big_t);
  const double b2 = st.a / 2.0;
  const double g1 = (big_v - st.v) - 2.0 * b2 * big_t;
  const double g2 = -2.0 * b2;
  const double b3 = g1 / t2 - g2 / (3.0 * big_t);
  const double b4 = -g1 / (2.0 * t3) + g2 / (4.0 * t2);
  const double t = k_dt;
  State next{};
  next.s = st.s + t * (st.v + t * (b2 + t * (b3 + t * b4)));
  next.v = st.v + t * (2.0 * b2 + t * (3.0 * b3 + t * (4.0 * b4)));
  next.a = 2.0 * b2 + t * (6.0 * b3 + t * (12.0 * b4));
  next.d = st.d + t * (st.dd + t * (a2 + t * (a3 + t * (a4 + t * a5))));
  next.dd = st.dd + t * (2.0 * a2 + t * (3.0 * a3 + t * (4.0 * a4 + t * (5.0 * a5))));
  next.ddd = 2.0 * a2 + t * (6.0 * a3 + t * (12.0 * a4 + t * (20.0 * a5)));
  return next;
}

}  // namespace frenet
