#include "policies.hpp"

#include <cmath>
#include <limits>

namespace demir::selection::detail {

// Both baselines pick among T_A (so C1 and C2 hold) with only `reqcs <= curcs`, no reservation
// for critical tasks, then fall back on joining like DPTSS so the comparison isolates t_s.
Decision baseline_decision(const DptssSelector& sel, const BeliefSnapshot& s, int ts) {
  Decision d;
  d.eligible = d.rough_schedule_size = 0;  // the baselines build no rough schedule
  d.active = sel.active_tasks().size();
  if (ts >= 0) {
    d.task = ts;
    if (ts == s.current_task())
      d.kind = DecisionKind::continue_current;
    else if (s.tasks[static_cast<std::size_t>(ts)].reqno <= 1 && sel.other_suitable_robots(ts) == 0)
      d.kind = DecisionKind::begin_directly;
    else
      d.kind = DecisionKind::auction;
    return d;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const int j : sel.joinable_tasks()) {
    const auto& b = s.tasks[static_cast<std::size_t>(j)];
    if (s.mission->tasks()[static_cast<std::size_t>(j)].reqcs > s.curcs) continue;
    if (static_cast<int>(b.coalition.size()) >= b.reqno) continue;
    const double jc = s.costs->join_cost(j);
    if (!std::isnan(jc) && jc < best) {
      best = jc;
      d.task = j;
    }
  }
  d.kind = d.task >= 0 ? DecisionKind::join : DecisionKind::idle;
  return d;
}

bool fits_capacity(const BeliefSnapshot& s, int t) {
  return t == s.current_task() || s.mission->tasks()[static_cast<std::size_t>(t)].reqcs <= s.curcs;
}

}  // namespace demir::selection::detail
