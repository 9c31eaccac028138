// The three policies share DptssSelector's sets; they differ in how t_s is chosen.
#include <demir/selection/dptss_selector.hpp>
#include <demir/selection/selection_policy.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace demir::selection {

SelectionPolicy::~SelectionPolicy() = default;

namespace {

// Paper: a full DPTSS on every call (the agent that wants repair uses DptssSelector directly).
class DptssPolicy final : public SelectionPolicy {
 public:
  explicit DptssPolicy(const Params& p) : selector_(DptssOptions::from(p)) {}
  Decision decide(const BeliefSnapshot& s) override {
    selector_.rebuild(s);  // keeps the mission's static graph between calls
    return selector_.decide(s);
  }
  const char* name() const override { return "dptss"; }

 private:
  DptssSelector selector_;
};

// Both baselines pick among T_A (so C1 and C2 hold) with only `reqcs <= curcs`, no reservation
// for critical tasks, then fall back on joining like DPTSS so the comparison isolates t_s.
Decision finish(const DptssSelector& sel, const BeliefSnapshot& s, int ts) {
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

bool fits(const BeliefSnapshot& s, int t) {
  return t == s.current_task() || s.mission->tasks()[static_cast<std::size_t>(t)].reqcs <= s.curcs;
}

class GreedyPolicy final : public SelectionPolicy {
 public:
  explicit GreedyPolicy(const Params& p) { p.allow({}); }
  Decision decide(const BeliefSnapshot& s) override {
    selector_.rebuild(s);
    int ts = -1;
    double best = std::numeric_limits<double>::infinity();
    for (const int t : selector_.active_tasks()) {  // ascending cost, then index
      if (!fits(s, t)) continue;
      const double c = s.costs->cost(t);
      if (c < best) {
        best = c;
        ts = t;
      }
    }
    return finish(selector_, s, ts);
  }
  const char* name() const override { return "greedy"; }

 private:
  DptssSelector selector_;
};

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform pick among the fitting active tasks. The stream is a hash of the seed and of what
// the snapshot says (self, time, progress), so the same seed and beliefs give the same pick.
class RandomPolicy final : public SelectionPolicy {
 public:
  explicit RandomPolicy(const Params& p) {
    p.allow({"seed"});
    seed_ = static_cast<std::uint64_t>(p.integer("seed", 1));
  }
  Decision decide(const BeliefSnapshot& s) override {
    selector_.rebuild(s);
    std::vector<int> pool;
    for (const int t : selector_.active_tasks())
      if (fits(s, t) && std::isfinite(s.costs->cost(t))) pool.push_back(t);
    std::sort(pool.begin(), pool.end());
    int ts = -1;
    if (!pool.empty()) {
      std::uint64_t now_bits = 0;
      std::memcpy(&now_bits, &s.now, sizeof now_bits);
      std::uint64_t achieved = 0;
      for (const auto& t : s.tasks) achieved += t.state() == TaskState::achieved;
      std::uint64_t h = splitmix(seed_);
      for (const std::uint64_t v : {static_cast<std::uint64_t>(s.self), now_bits, achieved,
                                    static_cast<std::uint64_t>(static_cast<std::int64_t>(s.current_task()))})
        h = splitmix(h ^ v);
      ts = pool[static_cast<std::size_t>(h % pool.size())];
    }
    return finish(selector_, s, ts);
  }
  const char* name() const override { return "random"; }

 private:
  std::uint64_t seed_{1};
  DptssSelector selector_;
};

}  // namespace

std::vector<std::string> selection_policy_names() { return {"dptss", "greedy", "random"}; }

std::unique_ptr<SelectionPolicy> make_selection_policy(const std::string& name, const Params& params) {
  if (name == "dptss") return std::make_unique<DptssPolicy>(params);
  if (name == "greedy") return std::make_unique<GreedyPolicy>(params);
  if (name == "random") return std::make_unique<RandomPolicy>(params);
  std::string msg = "unknown selection policy '" + name + "' (known: dptss, greedy, random)";
  if (const std::string near = nearest(name, selection_policy_names()); !near.empty())
    msg += "; did you mean '" + near + "'?";
  throw InputError(params.location(), msg);
}

}  // namespace demir::selection
