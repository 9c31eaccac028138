#pragma once
// TaskType: what a kind of task means — its relinfo schema, where it happens, how a robot
// executes its part, and how success and failure are detected (Table I: locate, pick-up,
// deliver, push, clean...). The mission validator calls validate() for each task of the type;
// each member of a coalition gets its own TaskExecution from start() when the coalition begins.
#include <demir/core/geometry.hpp>
#include <demir/interfaces/world_model.hpp>
#include <demir/interfaces/world_view.hpp>
#include <demir/mission/task.hpp>
#include <demir/mission/team.hpp>
#include <demir/plugin/plugin.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace demir {

// What one robot's execution sees and does on each tick.
class ExecutionContext : public WorldView {
 public:
  [[nodiscard]] virtual const Task& task() const = 0;
  [[nodiscard]] virtual const std::string& self() const = 0;
  [[nodiscard]] virtual const std::vector<std::string>& coalition() const = 0;  // sorted ids, self included
  [[nodiscard]] virtual const RobotSpec& spec() const = 0;
  [[nodiscard]] virtual const RobotState& state() const = 0;
  [[nodiscard]] virtual double dt() const = 0;  // s, length of this tick
  virtual void command(const RobotCommand& cmd) = 0;
  // The gathering handshake. Each member's step() reports Progress::in_place once it stands
  // where the task begins; the agent gathers these from every member (locally or by message)
  // and, once all are in place, answers true here from then on (the runner's `task_started`).
  // Task types do their joint work (counting work time, pushing) only while this is true.
  // Default true: a context that does not gather (a test, a single robot) starts at once.
  [[nodiscard]] virtual bool coalition_in_place() const { return true; }
  // The robot's consumable capacity left (the paper's curcs), in the units of the team's
  // `capacity`: what the agent believes, after every task's reqcs it spent and every
  // Progress::capacity_delta applied. Default: the spec's (full) capacity.
  [[nodiscard]] virtual double capacity() const { return spec().capacity; }
};

struct Progress {
  enum class Status { running, achieved, failed } status{Status::running};
  double fraction{0.0};  // 0..1, for progress reports
  int reqno_needed{0};   // > current reqno: the coalition is too small (e.g. the box does not move)
  std::string detail;    // why it failed, or what it is doing
  // This robot stands where the task begins and waits for (or does) the joint work. Reported
  // on every step from arrival on; see ExecutionContext::coalition_in_place().
  bool in_place{false};
  // Consumable capacity this step gives back (> 0, e.g. a recharge) or uses up (< 0), on top of
  // the task's reqcs, which the agent spends itself when the robot's share is done. Reported
  // once per unit: the agent adds each step's delta to curcs, clamped to [0, spec.capacity];
  // +infinity fills up, NaN is ignored. See docs/sdk.md (capacity) for why it is here.
  double capacity_delta{0.0};

  // This progress as a failure for `why`, everything else kept: `return p.failure("stuck")`.
  [[nodiscard]] Progress failure(std::string why) const {
    Progress f = *this;
    f.status = Status::failed;
    f.detail = std::move(why);
    return f;
  }
};

// One robot's share of executing a task. Made by the plugin: must not outlive its TaskType.
class TaskExecution {
 public:
  virtual ~TaskExecution() = default;
  virtual Progress step(ExecutionContext& ctx) = 0;
  // Opaque state for status messages, so a recovering coalition member can resume.
  [[nodiscard]] virtual std::string save() const { return {}; }
  // The inverse of save(), on a fresh execution (just made by TaskType::start, not yet
  // stepped): takes up the state `saved` describes, so that save() now returns `saved` and
  // stepping continues where the saved execution was. False, leaving the execution as it was
  // started, when the type cannot resume (the default) or `saved` is not a state it wrote.
  virtual bool restore(const std::string& saved) {
    (void)saved;
    return false;
  }
};

class DEMIR_API TaskType : public Plugin {
 public:
  static constexpr plugin::Kind kind = plugin::Kind::task_type;
  ~TaskType() override;

  // Checks a task's relinfo (and what it refers to in the scenario); throws InputError with the
  // location of the offending key (Params::fail).
  virtual void validate(const Task& task, const Scenario& scenario) const = 0;
  // Capabilities every robot executing the task must have, on top of its slots (e.g. gripper).
  [[nodiscard]] virtual std::vector<std::string> required_capabilities() const { return {}; }
  // What the world must provide for a task of this type to mean anything (space, a gripper,
  // movable objects...): validation refuses its tasks in a world without it. The contract suite
  // runs the valid task in a world that provides only this.
  [[nodiscard]] virtual WorldFeatures world_needs() const = 0;
  // Id of the cost-function plugin used unless the run config overrides it.
  [[nodiscard]] virtual std::string default_cost_function() const = 0;
  // Where the coalition gathers before it begins (nullopt: anywhere).
  [[nodiscard]] virtual std::optional<Vec2> start_location(const Task&, const WorldView&) const { return std::nullopt; }
  // Where a robot will be when the task is done (nullopt: where it started).
  [[nodiscard]] virtual std::optional<Vec2> final_location(const Task&, const WorldView&) const { return std::nullopt; }
  // Estimated time to execute once the coalition is in place, s (Alg. 1's completion times).
  [[nodiscard]] virtual double estimated_duration(const Task&, const WorldView&) const { return 0.0; }
  // Whether a robot in this state can take the task up now: false when something it holds or
  // is blocks it (pickup and deliver cannot begin while the gripper holds another object). A
  // robot that cannot is not offered the task: the agent's cost for it is infinite, so it
  // neither selects nor bids for it (docs/allocation.md, "Livelock"). Default true.
  [[nodiscard]] virtual bool can_begin(const Task&, const RobotState&) const { return true; }
  // Begins one robot's share of the task.
  [[nodiscard]] virtual std::unique_ptr<TaskExecution> start(const Task& task, ExecutionContext& ctx) const = 0;
};

}  // namespace demir
