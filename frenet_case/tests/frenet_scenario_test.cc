// The shared scenario data and the baseline's scenario facts (frenet_spec.md §2.2, §2.4, §2.8).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "entry_point_planner.h"
#include "frenet_baseline.h"
#include "frenet_driver.h"
#include "frenet_scenario.h"

namespace {

// Curvature of the reference path at s, from the spline's first and second derivatives.
double reference_curvature(const frenet::Scenario& sc, int m, double u)
{
  const double* k = sc.coef;
  const double dx = k[m + 12] + u * (2.0 * k[m + 24] + u * 3.0 * k[m + 36]);
  const double dy = k[m + 60] + u * (2.0 * k[m + 72] + u * 3.0 * k[m + 84]);
  const double ddx = 2.0 * k[m + 24] + 6.0 * k[m + 36] * u;
  const double ddy = 2.0 * k[m + 72] + 6.0 * k[m + 84] * u;
  return (dx * ddy - dy * ddx) / std::pow(dx * dx + dy * dy, 1.5);
}

}  // namespace

TEST_CASE("reference path: knots, interpolation and curvature", "[frenet][scenario]")
{
  const frenet::Scenario& sc = frenet::fot_scenario();
  CHECK(sc.knots[0] == 0.0);
  CHECK(sc.knots[12] == Approx(301.39).margin(0.005));
  const double wx[13] = {0, 25, 50, 75, 100, 125, 150, 175, 200, 225, 250, 275, 300};
  const double wy[13] = {0, 2, 5, 6, 4, 0, -4, -6, -5, -2, 0, 1, 0};
  for (int m = 0; m < 12; ++m) {
    INFO("segment " << m);
    const double h = sc.knots[m + 1] - sc.knots[m];
    CHECK(sc.coef[m] == wx[m]);
    CHECK(sc.coef[m + 48] == wy[m]);
    const double x_end = sc.coef[m] + h * (sc.coef[m + 12] + h * (sc.coef[m + 24] + h * sc.coef[m + 36]));
    const double y_end = sc.coef[m + 48] + h * (sc.coef[m + 60] + h * (sc.coef[m + 72] + h * sc.coef[m + 84]));
    CHECK(x_end == Approx(wx[m + 1]).margin(1e-9));
    CHECK(y_end == Approx(wy[m + 1]).margin(1e-9));
  }
  // Natural ends: zero second derivative at s_0 and s_12.
  CHECK(sc.coef[24] == 0.0);
  CHECK(sc.coef[72] == 0.0);
  const double h11 = sc.knots[12] - sc.knots[11];
  CHECK(2.0 * sc.coef[35] + 6.0 * sc.coef[47] * h11 == Approx(0.0).margin(1e-12));
  double k_max = 0.0;
  for (int m = 0; m < 12; ++m) {
    const double h = sc.knots[m + 1] - sc.knots[m];
    for (int q = 0; q <= 100; ++q) {
      k_max = std::max(k_max, std::abs(reference_curvature(sc, m, h * q / 100.0)));
    }
  }
  CHECK(k_max == Approx(0.0053).margin(0.0002));
}

TEST_CASE("candidate counts follow spec 2.8", "[frenet][scenario]")
{
  CHECK(frenet::lateral_count_for_candidates(4000) == 40);
  CHECK(frenet::lateral_count_for_candidates(8000) == 80);
  CHECK(frenet::lateral_count_for_candidates(400000) == 4000);
  CHECK(frenet::lateral_count_for_candidates(3000) == 0);
  CHECK(frenet::lateral_count_for_candidates(4500) == 0);
  CHECK(frenet::lateral_count_for_candidates(401000) == 0);
  CHECK(frenet::lateral_min(40) == -5.0);
  CHECK(frenet::lateral_min(50) == -6.25);
}

TEST_CASE("baseline closed loop reproduces the scenario facts of spec 2.4", "[frenet][baseline]")
{
  auto planner = frenet::make_entry_point_planner(&frenet_baseline);
  const frenet::RunResult run = frenet::run_closed_loop(*planner, 40, 45, 0, frenet::KeepArrays::yes);
  REQUIRE(run.ok);
  REQUIRE(run.cycles.size() == 45);
  int fmin = 1 << 30;
  int fmax = 0;
  for (const frenet::CycleRecord& r : run.cycles) {
    int count = 0;
    for (unsigned char f : r.output.feasible) count += f;
    CHECK(count == r.output.n_feasible);
    fmin = std::min(fmin, r.output.n_feasible);
    fmax = std::max(fmax, r.output.n_feasible);
    // The winner is the feasible argmin, ties to the smallest index.
    const int w = r.output.winner;
    REQUIRE(w >= 0);
    for (size_t c = 0; c < r.output.cost.size(); ++c) {
      if (!r.output.feasible[c]) continue;
      if (static_cast<int>(c) < w) CHECK(r.output.cost[c] > r.output.cost[w]);
      if (static_cast<int>(c) > w) CHECK(r.output.cost[c] >= r.output.cost[w]);
    }
  }
  CHECK(fmin == 31);
  CHECK(fmax == 2012);
  // The spec's "ends at s ~ 104.4 m, v ~ 10.07 m/s" is the state the 45th cycle plans from (44
  // updates); applying the 45th winner moves on to s ~ 106.93 m, v ~ 10.043 m/s.
  const frenet::State& last_input = run.cycles.back().input;
  CHECK(last_input.s == Approx(104.4).margin(0.05));
  CHECK(last_input.v == Approx(10.07).margin(0.005));
  const frenet::State& after = run.cycles.back().output.next;
  CHECK(after.s == Approx(106.932).margin(0.001));
  CHECK(after.v == Approx(10.043).margin(0.001));
}
