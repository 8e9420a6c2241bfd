#include "entry_point_planner.h"


namespace frenet {
namespace {

class EntryPointPlanner final : public Planner {
 public:
  EntryPointPlanner(EntryPoint entry, void (*finish)(), CallCheck check)
      : m_entry(entry), m_finish(finish), m_check(check)
  {
  }
  ~EntryPointPlanner() override
  {
    if (m_finish) m_finish();
  }

  bool plan(const State& st, int n_d, CycleOutput& out, std::string& error) override
  {
    const int n_cand = n_d * k_num_horizons * k_num_speeds;
    if (n_d <= 0 || n_d > k_max_lateral) {
      error = "candidate count out of range";
      return false;
    }
    const Scenario& sc = fot_scenario();
    out.cost.resize(static_cast<size_t>(n_cand));
    if (m_capacity < static_cast<size_t>(n_cand)) {
      m_feasible.reset(new bool[static_cast<size_t>(n_cand)]);
      m_capacity = static_cast<size_t>(n_cand);
    }
    int cost_size = 0;
    int feasible_size = 0;
    double winner = 0.0;
    double n_feasible = 0.0;
    double next[6] = {0, 0, 0, 0, 0, 0};
    m_entry(st.s, st.v, st.a, st.d, st.dd, st.ddd, static_cast<double>(n_d), sc.knots, sc.coef,
            sc.obstacles, sc.r_robot, sc.v_max, sc.a_max, sc.k_max, sc.k_j, sc.k_t, sc.k_d,
            sc.k_lat, sc.k_lon, sc.v_ref, out.cost.data(), &cost_size, m_feasible.get(),
            &feasible_size, &winner, &n_feasible, next);
    if (m_check && !m_check(error)) return false;
    if (cost_size != n_cand || feasible_size != n_cand) {
      error = "entry point returned " + std::to_string(cost_size) + " costs and " +
              std::to_string(feasible_size) + " flags for " + std::to_string(n_cand) +
              " candidates";
      return false;
    }
    out.feasible.resize(static_cast<size_t>(n_cand));
    for (size_t c = 0; c < static_cast<size_t>(n_cand); ++c) out.feasible[c] = m_feasible[c];
    out.winner = static_cast<int>(winner) - 1;  // the entry point's winner is 1-based, 0 = none
    out.n_feasible = static_cast<int>(n_feasible);
    out.next = State{next[0], next[1], next[2], next[3], next[4], next[5]};
    return true;
  }

 private:
  EntryPoint m_entry;
  void (*m_finish)();
  CallCheck m_check;
  std::unique_ptr<bool[]> m_feasible;  // boolean_T scratch the entry point writes
  size_t m_capacity = 0;
};

}  // namespace

std::unique_ptr<Planner> make_entry_point_planner(EntryPoint entry, void (*finish)(),
                                                  CallCheck check)
{
  return std::make_unique<EntryPointPlanner>(entry, finish, check);
}

}  // namespace frenet
