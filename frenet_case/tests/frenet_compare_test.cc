// frenet_compare: NaN in a state, the next state or a winner cost is a difference (never hidden
// by max() or a '>' test), NaN on both sides is equal, infinities compare as values.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "frenet_compare.h"

namespace {
frenet::RunResult one_cycle(double s, double next_v, double cost) {
  frenet::RunResult r;
  frenet::CycleRecord c;
  c.input.s = s;
  c.output.winner = 0;
  c.output.n_feasible = 1;
  c.output.winner_cost = cost;
  c.output.next.v = next_v;
  r.cycles.push_back(c);
  return r;
}
frenet::CompareOptions states_and_costs() {
  frenet::CompareOptions o;
  o.compare_arrays = false;
  return o;
}
}  // namespace

TEST_CASE("a NaN on one side is a mismatch in every compared field", "[compare]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const frenet::RunResult ref = one_cycle(1.0, 2.0, 3.0);
  CHECK(frenet::compare_runs(ref, ref, states_and_costs()).ok);
  CHECK_FALSE(frenet::compare_runs(ref, one_cycle(nan, 2.0, 3.0), states_and_costs()).ok);
  CHECK_FALSE(frenet::compare_runs(ref, one_cycle(1.0, nan, 3.0), states_and_costs()).ok);
  CHECK_FALSE(frenet::compare_runs(ref, one_cycle(1.0, 2.0, nan), states_and_costs()).ok);
  CHECK_FALSE(frenet::compare_runs(one_cycle(nan, 2.0, 3.0), ref, states_and_costs()).ok);
}

TEST_CASE("NaN on both sides is equal; infinities compare as values", "[compare]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(frenet::compare_runs(one_cycle(nan, 2.0, inf), one_cycle(nan, 2.0, inf), states_and_costs()).ok);
  CHECK_FALSE(frenet::compare_runs(one_cycle(1.0, 2.0, inf), one_cycle(1.0, 2.0, -inf), states_and_costs()).ok);
  CHECK_FALSE(frenet::compare_runs(one_cycle(1.0, 2.0, inf), one_cycle(1.0, 2.0, 1e300), states_and_costs()).ok);
}
