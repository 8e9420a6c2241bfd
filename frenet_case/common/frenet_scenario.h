// The FOT-4000 scenario every variant shares (frenet_spec.md §2): the reference-path spline,
// computed once on the host, the obstacles, limits, weights and the candidate grid.
#pragma once

#include <cstdint>

namespace frenet {

constexpr int k_num_knots = 13;
constexpr int k_num_segments = 12;
constexpr int k_num_obstacles = 8;
constexpr int k_num_horizons = 10;  // N_T
constexpr int k_num_speeds = 10;    // N_V
constexpr int k_max_samples = 26;   // N_j for the longest horizon
constexpr int k_base_lateral = 40;  // N_D at 4,000 candidates
// Upper bound of the export's bounded-size outputs: N_D <= 4000, i.e. 400,000 candidates.
constexpr int k_max_lateral = 4000;
constexpr int k_max_candidates = k_max_lateral * k_num_horizons * k_num_speeds;
constexpr double k_dt = 0.25;

// The numbers passed to every variant. Array layouts are MATLAB's (column-major), as the export's
// entry point takes them: coef is 12x8 = [ax bx cx ex ay by cy ey] per segment, obstacles 8x3 =
// [x y r].
struct Scenario {
  double knots[k_num_knots];
  double coef[k_num_segments * 8];
  double obstacles[k_num_obstacles * 3];
  double r_robot;
  double v_max;
  double a_max;
  double k_max;
  double k_j;
  double k_t;
  double k_d;
  double k_lat;
  double k_lon;
  double v_ref;
};

// The spec's scenario; the spline coefficients are solved once (natural cubic spline, §2.2).
const Scenario& fot_scenario();

// The Frenet state (s, s', s'', d, d', d'').
struct State {
  double s;
  double v;
  double a;
  double d;
  double dd;
  double ddd;
};

constexpr State k_initial_state{0.0, 7.5, 0.0, 2.0, 0.0, 0.0};

// N_D for a candidate count 4000 + k*1000 (k >= 0) up to k_max_candidates; 0 when the count is
// not of that form.
int lateral_count_for_candidates(long long candidates);

// d_min = -5.0 - 1.25*m for N_D = 40 + 10*m (§2.8); exact in binary.
double lateral_min(int n_d);

// The winner's polynomials at t = dt, the next state of the closed loop (§2.4). `candidate` is
// the 0-based index c of §2.1.
State next_state(const State& state, int candidate, int n_d, const Scenario& scenario);

}  // namespace frenet
