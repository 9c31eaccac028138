#pragma once
// Runs one robot's share of its current task: TaskType::start, then TaskExecution::step on each
// tick, with the shared WorldExecutionContext over the agent's beliefs and its own RobotState.
// It also keeps the robot's consumable capacity as the execution changes it (docs/sdk.md), and
// resumes a task from the state its previous coalition saved (docs/allocation.md, Resuming).
#include <demir/agent/belief_view.hpp>
#include <demir/agent/saved_execution.hpp>
#include <demir/execution/world_execution_context.hpp>
#include <demir/interfaces/task_type.hpp>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace demir::agent {

class Executor final {
 public:
  Executor(const TaskType& type, const Task& task, const RobotSpec& spec, const BeliefView& view,
           std::vector<std::string> coalition);

  // Steps the execution (starting it on the first call); the command it gave is in
  // last_command(), and its Progress::capacity_delta is applied to capacity().
  Progress step(const RobotState& state, double dt);
  void set_coalition(std::vector<std::string> members) { ctx_.set_coalition(std::move(members)); }
  void set_in_place(bool v) { ctx_.set_coalition_in_place(v); }
  [[nodiscard]] const RobotCommand& last_command() const { return ctx_.last_command(); }
  // The task as this coalition knows it: its slots grow when reqno rises at run time.
  [[nodiscard]] Task& mutable_task() { return ctx_.mutable_task(); }

  // The robot's curcs, as the agent believes it before a step; what the execution sees.
  void set_capacity(double curcs) { ctx_.set_capacity(curcs); }
  [[nodiscard]] double capacity() const { return ctx_.capacity(); }
  // The robot's share is done: the task's reqcs is spent. Returns the capacity left.
  double complete_share() { return ctx_.change_capacity(-ctx_.task().reqcs); }
  [[nodiscard]] const ExecutionContext& context() const { return ctx_; }

  // Resuming: the state the execution takes up (TaskExecution::restore) when the first step
  // starts it; ignored once started. A state the type refuses leaves it starting afresh.
  void resume_from(SavedExecution saved) {
    if (!exec_) resume_ = std::move(saved);
  }
  [[nodiscard]] bool begun() const { return exec_ != nullptr; }
  // The state the execution took up, once, after the step that started it; nullopt when it
  // started afresh (or was asked again).
  [[nodiscard]] std::optional<SavedExecution> take_resumed() { return std::exchange(resumed_, std::nullopt); }
  // The execution's save(), for the robot's status; "" before the first step.
  [[nodiscard]] std::string save() const { return exec_ ? exec_->save() : std::string(); }

 private:
  const TaskType& type_;
  WorldExecutionContext ctx_;
  std::unique_ptr<TaskExecution> exec_;
  SavedExecution resume_;
  std::optional<SavedExecution> resumed_;
};

}  // namespace demir::agent
