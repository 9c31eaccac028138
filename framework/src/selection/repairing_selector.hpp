#pragma once
// A DptssSelector kept up to date across a policy's calls. Agents call their policy once per
// change of their beliefs, on a snapshot they edit in place; instead of a rebuild per call,
// sync() compares the snapshot with what the sets were computed from (task states and reqnos,
// self's task, the team) and repairs the selector task by task (DptssSelector::on_task_changed);
// a team change, a different mission or many changed tasks rebuild. Costs are re-queried on
// every call (self moves between decisions), as in a rebuild. The sets equal a rebuild's exactly
// (tests/selection, PolicyRepairEqualsRebuild), so every policy built on the sets shares it.
#include <demir/selection/dptss_selector.hpp>

#include <string>
#include <vector>

namespace demir::selection::detail {

class RepairingSelector {
 public:
  explicit RepairingSelector(DptssOptions options = {}) : selector_(options) {}

  // Brings the sets up to date with `s` (validating it, as a rebuild does).
  const DptssSelector& sync(const BeliefSnapshot& s) {
    if (!repair(s)) {
      seen_.mission = nullptr;  // a rebuild that throws (a bad cost) leaves nothing to repair
      selector_.rebuild(s);     // keeps the mission's static graph between calls
      remember(s);
    }
    return selector_;
  }

 private:
  // What the selector's sets depend on besides costs, as of the last sync.
  struct Seen {
    const Mission* mission{nullptr};  // nullptr: nothing valid to repair
    int self{-1};
    std::uint64_t team_version{0}, alive_version{0};
    std::vector<TaskState> state;
    std::vector<int> reqno;
    std::vector<char> alive;
    std::vector<std::vector<std::string>> capabilities;
  };

  void remember(const BeliefSnapshot& s) {
    seen_.mission = s.mission;
    seen_.state.resize(s.tasks.size());
    seen_.reqno.resize(s.tasks.size());
    for (std::size_t i = 0; i < s.tasks.size(); ++i) {
      seen_.state[i] = s.tasks[i].state();
      seen_.reqno[i] = s.tasks[i].reqno;
    }
    seen_.self = s.self;
    seen_.team_version = s.team_version;
    seen_.alive_version = s.alive_version;
    seen_.alive.resize(s.robots.size());
    seen_.capabilities.resize(s.robots.size());
    for (std::size_t r = 0; r < s.robots.size(); ++r) {
      seen_.alive[r] = s.robots[r].alive;
      seen_.capabilities[r] = s.robots[r].capabilities;
    }
  }
  [[nodiscard]] bool same_team(const BeliefSnapshot& s) const {
    if (s.self != seen_.self || s.robots.size() != seen_.alive.size()) return false;
    // Known, unchanged versions vouch for the capabilities and the alive flags.
    const bool same_caps = BeliefSnapshot::unchanged(s.team_version, seen_.team_version);
    if (same_caps && BeliefSnapshot::unchanged(s.alive_version, seen_.alive_version)) return true;
    for (std::size_t r = 0; r < s.robots.size(); ++r)
      if (s.robots[r].alive != static_cast<bool>(seen_.alive[r]) ||
          (!same_caps && s.robots[r].capabilities != seen_.capabilities[r]))
        return false;
    return true;
  }

  // False when a rebuild is needed (or cheaper).
  bool repair(const BeliefSnapshot& s) {
    if (s.tasks.empty() || seen_.mission != s.mission || seen_.state.size() != s.tasks.size() || !same_team(s))
      return false;
    s.validate();  // what a rebuild checks first
    changed_.clear();
    const std::size_t limit = s.tasks.size() / 8 + 16;  // past this, sorted inserts cost more than a rebuild
    for (std::size_t i = 0; i < s.tasks.size(); ++i) {
      const TaskBelief& b = s.tasks[i];
      if (b.state() == seen_.state[i] && b.reqno == seen_.reqno[i]) continue;
      if (changed_.size() == limit) return false;
      changed_.push_back(static_cast<int>(i));
    }
    // on_task_changed also picks up a change of self's own task (robots[self].task).
    const int current = s.current_task();
    seen_.mission = nullptr;  // until the repair is complete: a throwing cost oracle leaves it half done
    if (changed_.empty()) selector_.on_task_changed(s, current >= 0 ? current : 0);
    for (const int i : changed_) {
      selector_.on_task_changed(s, i);
      seen_.state[static_cast<std::size_t>(i)] = s.tasks[static_cast<std::size_t>(i)].state();
      seen_.reqno[static_cast<std::size_t>(i)] = s.tasks[static_cast<std::size_t>(i)].reqno;
    }
    selector_.on_costs_changed(s);
    seen_.mission = s.mission;
    return true;
  }

  DptssSelector selector_;
  Seen seen_;
  std::vector<int> changed_;
};

}  // namespace demir::selection::detail
