#pragma once
// DPTSS (Sec. IV-B, Algorithms 1-3 of the paper) for one robot, with the rough schedule kept
// between calls and repaired after single events instead of rebuilt. docs/dptss.md gives every
// reading of the paper taken here.
//
// Use: rebuild(s) once, then after each change the agent applies to its BeliefSnapshot call the
// matching on_*() with the updated snapshot, then decide(s). The result equals
// rebuild(s) + decide(s) exactly (tests/selection check it on random missions).
#include <demir/config/params.hpp>
#include <demir/selection/belief_snapshot.hpp>
#include <demir/selection/decision.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace demir::selection {

struct DptssOptions {
  // A task is critical when P_ct >= this (paper: 0.5).
  double critical_threshold{0.5};
  // Algorithm 2 selects top(S_R) only (paper's pseudocode, `top`), or the first task of S_R's
  // active part that passes the capacity check (the prose: "the active task on top of the rough
  // schedule that can be executable", `first_fitting`).
  enum class SelectFrom { top, first_fitting } select_from{SelectFrom::top};
  // Algorithm 3's "profitable to join": only coalitions that lack members (`understaffed`), or
  // also those where self's join cost is below the coalition's current execution cost (`cheaper`).
  enum class JoinWhen { understaffed, cheaper } join_when{JoinWhen::understaffed};
  // How many entries of S_R and L_C a Decision carries (0: all).
  std::size_t schedule_preview{8};

  // Keys: critical_threshold, select_from (top|first_fitting), join_when (understaffed|cheaper),
  // schedule_preview. Unknown keys and values are InputErrors with FILE:LINE:COL.
  static DptssOptions from(const Params& params);
};

class DEMIR_API DptssSelector {
 public:
  explicit DptssSelector(DptssOptions options = {});
  ~DptssSelector();
  DptssSelector(DptssSelector&&) noexcept;
  DptssSelector& operator=(DptssSelector&&) noexcept;

  // Full computation of the sets from the snapshot (validates it; InputError when inconsistent).
  void rebuild(const BeliefSnapshot& s);

  // Repairs after one change already applied to `s`. Each requires a previous rebuild() on a
  // snapshot of the same mission and team size (robot_added: one more robot, appended).
  void on_task_achieved(const BeliefSnapshot& s, int task);
  void on_task_changed(const BeliefSnapshot& s, int task);     // state open<->in_execution, coalition
  void on_reqno_changed(const BeliefSnapshot& s, int task);    // s.tasks[task].reqno is the new value
  void on_robot_added(const BeliefSnapshot& s, int robot);     // robot == s.robots.size() - 1
  void on_robot_failed(const BeliefSnapshot& s, int robot);    // s.robots[robot].alive == false
  void on_costs_changed(const BeliefSnapshot& s);              // self moved: every cost may differ
  // curcs and now are read at decide() time: changing them needs no call. When self's own
  // commitment (robots[self].task) changes, call on_task_changed for the old and the new task.

  // Algorithms 2 and 3 on the maintained sets. Requires rebuild().
  [[nodiscard]] Decision decide(const BeliefSnapshot& s) const;

  // The sets of Sec. IV-B for self, valid after rebuild() or a repair.
  [[nodiscard]] bool suitable(int task) const;
  [[nodiscard]] bool executable(int task) const;
  [[nodiscard]] bool eligible(int task) const;  // T_E
  [[nodiscard]] bool active(int task) const;    // T_A
  [[nodiscard]] bool critical(int task) const;  // in L_C
  [[nodiscard]] double criticality(int task) const;  // P_ct; 0 when not suitable
  [[nodiscard]] std::vector<int> eligible_tasks() const;  // ascending index
  [[nodiscard]] std::vector<int> active_tasks() const;    // S_R order (cost, then index)
  [[nodiscard]] std::vector<int> inactive_tasks() const;  // ascending index
  [[nodiscard]] std::vector<int> critical_list() const;   // L_C, P_ct descending, then index
  // Tasks in execution by others that self could join (suitable, predecessors achieved), ascending.
  [[nodiscard]] std::vector<int> joinable_tasks() const;
  // Alive robots other than self that fit at least one slot of `task`.
  [[nodiscard]] int other_suitable_robots(int task) const;
  // S_R (Algorithm 1): T_A by (cost, index), then T_I by (estimated completion time, index).
  // A topological order of T_E. Costs O(n log n); not needed by decide().
  [[nodiscard]] std::vector<int> rough_schedule(const BeliefSnapshot& s) const;

  // Bytes the selector holds per mission (for the <= 256 B/task budget, with the snapshot's).
  [[nodiscard]] std::size_t memory_bytes() const;

  struct State;  // opaque; public only so the implementation's helpers can name it

 private:
  void rebuild_sets(const BeliefSnapshot& s);  // rebuild() without validating the snapshot
  void retag_team(const BeliefSnapshot& s);
  DptssOptions options_;
  std::unique_ptr<State> state_;
};

// Bytes a snapshot holds (tasks, robots, coalitions), for the memory budget.
DEMIR_API std::size_t memory_bytes(const BeliefSnapshot& s);

}  // namespace demir::selection
