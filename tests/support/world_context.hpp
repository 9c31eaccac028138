#pragma once
// An ExecutionContext for one robot over a WorldModel, without agents: lets a test step a task
// type's execution against a real world. `#include "support/world_context.hpp"`.
#include <demir/interfaces/task_type.hpp>
#include <demir/interfaces/world_model.hpp>

#include <string>
#include <vector>

namespace demir::test {

class WorldContext final : public ExecutionContext {
 public:
  WorldContext(WorldModel& world, const Scenario& scenario, const Task& task, const RobotSpec& robot,
               std::vector<std::string> coalition, double dt, bool spatial);

  // Re-reads the robot's state from the world; call before each execution step.
  void refresh();
  // What coalition_in_place() answers: the test plays the agent's part of the handshake.
  void set_coalition_in_place(bool v) { coalition_in_place_ = v; }

  [[nodiscard]] const Scenario& scenario() const override { return scenario_; }
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override { return world_.object_pose(id); }
  [[nodiscard]] double now() const override { return world_.time(); }
  [[nodiscard]] bool spatial() const override { return spatial_; }
  [[nodiscard]] const Task& task() const override { return task_; }
  [[nodiscard]] const std::string& self() const override { return robot_.id; }
  [[nodiscard]] const std::vector<std::string>& coalition() const override { return coalition_; }
  [[nodiscard]] const RobotSpec& spec() const override { return robot_; }
  [[nodiscard]] const RobotState& state() const override { return state_; }
  [[nodiscard]] double dt() const override { return dt_; }
  void command(const RobotCommand& cmd) override { world_.command(robot_.id, cmd); }
  [[nodiscard]] bool coalition_in_place() const override { return coalition_in_place_; }

 private:
  WorldModel& world_;
  const Scenario& scenario_;
  const Task& task_;
  const RobotSpec& robot_;
  std::vector<std::string> coalition_;
  double dt_;
  bool spatial_;
  bool coalition_in_place_{true};
  RobotState state_;
};

}  // namespace demir::test
