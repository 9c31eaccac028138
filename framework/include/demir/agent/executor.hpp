#pragma once
// Runs one robot's share of its current task: TaskType::start, then TaskExecution::step on each
// tick with an ExecutionContext backed by the agent's beliefs and its own RobotState.
#include <demir/agent/belief_view.hpp>
#include <demir/interfaces/task_type.hpp>

#include <memory>
#include <string>
#include <vector>

namespace demir::agent {

class Executor final : public ExecutionContext {
 public:
  Executor(const TaskType& type, const Task& task, const RobotSpec& spec, const BeliefView& view,
           std::vector<std::string> coalition);

  // Steps the execution (starting it on the first call); the command it gave is in command().
  Progress step(const RobotState& state, double dt);
  void set_coalition(std::vector<std::string> members) { coalition_ = std::move(members); }
  void set_in_place(bool v) { in_place_ = v; }
  [[nodiscard]] const RobotCommand& last_command() const { return cmd_; }
  // The task as this coalition knows it: its slots grow when reqno rises at run time.
  [[nodiscard]] Task& mutable_task() { return task_; }

  [[nodiscard]] const Scenario& scenario() const override { return view_.scenario(); }
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override { return view_.object_pose(id); }
  [[nodiscard]] double now() const override { return view_.now(); }
  [[nodiscard]] bool spatial() const override { return view_.spatial(); }
  [[nodiscard]] const Task& task() const override { return task_; }
  [[nodiscard]] const std::string& self() const override { return spec_.id; }
  [[nodiscard]] const std::vector<std::string>& coalition() const override { return coalition_; }
  [[nodiscard]] const RobotSpec& spec() const override { return spec_; }
  [[nodiscard]] const RobotState& state() const override { return state_; }
  [[nodiscard]] double dt() const override { return dt_; }
  void command(const RobotCommand& cmd) override { cmd_ = cmd; }
  [[nodiscard]] bool coalition_in_place() const override { return in_place_; }

 private:
  const TaskType& type_;
  Task task_;  // a copy: reqno may grow at run time
  const RobotSpec& spec_;
  const BeliefView& view_;
  std::vector<std::string> coalition_;
  std::unique_ptr<TaskExecution> exec_;
  RobotState state_;
  RobotCommand cmd_;
  double dt_{0.0};
  bool in_place_{false};
};

}  // namespace demir::agent
