#pragma once
// What one robot believes when it selects a task (Sec. IV-B of the paper): the state of every
// task and robot, by dense index. A BeliefSnapshot is plain data owned by the caller (the agent
// keeps one and updates it from messages); selection reads it and never keeps a reference.
#include <demir/mission/mission.hpp>
#include <demir/mission/task.hpp>
#include <demir/mission/team.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace demir::selection {

// A robot's cost estimates, in seconds, for the robot that selects (Table I of the paper).
// Implemented by the agent on top of its CostFunction plugin; must be deterministic and cheap
// enough to be called once per task and decision.
class DEMIR_API CostOracle {
 public:
  virtual ~CostOracle();
  // Cost for self to execute task `task` (dense index) from where it is, or will be when its
  // current task ends. For the robot's own current task: the remaining cost. +inf: never.
  [[nodiscard]] virtual double cost(int task) const = 0;
  // Cost for self to join the coalition that executes `task` now. +inf: cannot join.
  [[nodiscard]] virtual double join_cost(int task) const = 0;
};

// One task as a robot believes it. The static parts (slots' capabilities, deps, reqcs) come from
// the Mission; these are the parts that change at run time.
struct TaskBelief {
  PrecInfo precinfo;             // state (open / in_execution / achieved), est. achievement time, cost
  int reqno{1};                  // current total of robots needed; may differ from the mission's
  std::vector<int> coalition;    // robot indices (into BeliefSnapshot::robots) executing the task

  [[nodiscard]] TaskState state() const { return precinfo.state; }
};

struct RobotBelief {
  std::string id;
  std::vector<std::string> capabilities;  // sorted, unique
  bool alive{true};                       // believed alive (not failed, still heard from)
  int task{-1};                           // dense index of its current commitment, -1 none
};

struct BeliefSnapshot {
  const Mission* mission{nullptr};  // static task model; indexed (Mission::index() called)
  std::vector<TaskBelief> tasks;    // one per mission task, same dense order
  std::vector<RobotBelief> robots;  // the known team, self included
  int self{-1};                     // index of the selecting robot in `robots`
  double curcs{std::numeric_limits<double>::infinity()};  // self's remaining consumable capacity
  double now{0.0};                  // simulated time of the snapshot, s (given, never read from a clock)
  const CostOracle* costs{nullptr}; // self's costs; required by every policy
  // Robots believed failed still count as the team's for what it can staff: over a radio that
  // does not reach across the arena, silence mostly means out of range (docs/allocation.md,
  // Partial connectivity).
  bool unheard_count{false};
  // Who is on the team and what each robot can do, as a number its owner changes whenever
  // `robots` gains or loses one or a robot's capabilities change (alive flags and tasks do not
  // count). A policy that kept state between calls then compares it instead of every robot's
  // capabilities; 0 = not kept, compared in full.
  std::uint64_t team_version{0};
  // The same for the robots' `alive` flags: changed whenever one of them changes; 0 = not kept.
  // A decision otherwise reads every robot's record to find the team unchanged (on a team of 200,
  // 200 cache lines a decision).
  std::uint64_t alive_version{0};
  // Whether one of those versions, now `version`, still vouches for what was read at `seen`.
  [[nodiscard]] static bool unchanged(std::uint64_t version, std::uint64_t seen) { return version != 0 && version == seen; }

  [[nodiscard]] int current_task() const { return robots.at(static_cast<std::size_t>(self)).task; }

  // The snapshot the mission starts with: every task open with the mission's reqno, every robot
  // alive and uncommitted. Capabilities are copied from the team.
  [[nodiscard]] static BeliefSnapshot initial(const Mission& mission, const Team& team, int self,
                                              const CostOracle& costs);

  // Throws InputError naming the first inconsistency (sizes, indices out of range, reqno < 0,
  // missing mission or oracle). Every policy calls it, so a bad snapshot never crashes.
  void validate() const;
};

}  // namespace demir::selection
