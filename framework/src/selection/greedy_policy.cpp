// Baseline: the cheapest active task now; no rough schedule, no critical list, no reservation.
#include "policies.hpp"
#include "repairing_selector.hpp"

#include <limits>

namespace demir::selection::detail {

namespace {

class GreedyPolicy final : public SelectionPolicy {
 public:
  explicit GreedyPolicy(const Params& p) { p.allow({}); }
  Decision decide(const BeliefSnapshot& s) override {
    const auto& sel = selector_.sync(s);
    int ts = -1;
    double best = std::numeric_limits<double>::infinity();
    for (const int t : sel.active_tasks()) {  // ascending cost, then index
      if (!fits_capacity(s, t)) continue;
      const double c = s.costs->cost(t);
      if (c < best) {
        best = c;
        ts = t;
      }
    }
    return baseline_decision(sel, s, ts);
  }
  const char* name() const override { return "greedy"; }

 private:
  RepairingSelector selector_;  // the same sets as a rebuild per call, repaired
};

}  // namespace

std::unique_ptr<SelectionPolicy> make_greedy_policy(const Params& p) { return std::make_unique<GreedyPolicy>(p); }

}  // namespace demir::selection::detail
