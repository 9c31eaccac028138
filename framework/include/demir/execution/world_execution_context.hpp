#pragma once
// The one ExecutionContext: what one robot's TaskExecution sees and does on each tick, over any
// WorldView — an agent's beliefs in a run (agent::Executor), a world's ground truth in a test,
// a contract suite or a plugin author's own test. Its owner plays the agent's part: it sets the
// robot's state before each step (set_state, or refresh() from the world), answers the
// gathering handshake (set_coalition_in_place) and keeps the capacity (change_capacity). The
// command a step gives is kept in last_command() and, over a WorldModel, sent to it at once.
#include <demir/execution/world_model_view.hpp>
#include <demir/interfaces/task_type.hpp>

#include <memory>
#include <string>
#include <vector>

namespace demir {

class DEMIR_API WorldExecutionContext : public ExecutionContext {
 public:
  // Over a world's ground truth: refresh() reads the robot's state from `world` and command()
  // drives the robot there. `scenario` must outlive the context.
  WorldExecutionContext(WorldModel& world, const Scenario& scenario, Task task, RobotSpec spec,
                        std::vector<std::string> coalition, double dt);
  // Over `view` (an agent's beliefs, a mission as declared), which must outlive the context.
  // With `world`, refresh() and command() use it as above; without, the owner calls set_state().
  WorldExecutionContext(const WorldView& view, Task task, RobotSpec spec, std::vector<std::string> coalition,
                        double dt, WorldModel* world = nullptr);
  // It may point into itself (the ground-truth view).
  WorldExecutionContext(const WorldExecutionContext&) = delete;
  WorldExecutionContext& operator=(const WorldExecutionContext&) = delete;

  // A new tick: the robot's state as the world says now (no-op without a world), and no command
  // yet, so an execution that gives none stands the robot still, as in a run.
  void refresh();
  void set_state(const RobotState& state);
  void set_dt(double dt) { dt_ = dt; }
  // Sorted here, as the agents sort coalitions.
  void set_coalition(std::vector<std::string> members);
  void set_coalition_in_place(bool v) { in_place_ = v; }
  // Objects where the mission declared them instead of the ground truth (ground-truth contexts).
  void set_declared_objects(bool v);
  // curcs: adds `delta` and clamps to [0, spec().capacity] (+inf fills up, NaN is ignored).
  // Returns the capacity now.
  double change_capacity(double delta);
  void set_capacity(double curcs);
  [[nodiscard]] const RobotCommand& last_command() const { return cmd_; }
  // The task as this coalition knows it: its slots grow when reqno rises at run time.
  [[nodiscard]] Task& mutable_task() { return task_; }

  [[nodiscard]] const Scenario& scenario() const override { return view_->scenario(); }
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override { return view_->object_pose(id); }
  [[nodiscard]] double now() const override { return view_->now(); }
  [[nodiscard]] bool spatial() const override { return view_->spatial(); }
  [[nodiscard]] const Task& task() const override { return task_; }
  [[nodiscard]] const std::string& self() const override { return spec_.id; }
  [[nodiscard]] const std::vector<std::string>& coalition() const override { return coalition_; }
  [[nodiscard]] const RobotSpec& spec() const override { return spec_; }
  [[nodiscard]] const RobotState& state() const override { return state_; }
  [[nodiscard]] double dt() const override { return dt_; }
  void command(const RobotCommand& cmd) override;
  // Default true: a context nobody gathers for (one robot, a unit test) starts at once.
  [[nodiscard]] bool coalition_in_place() const override { return in_place_; }
  [[nodiscard]] double capacity() const override { return capacity_; }

 private:
  std::unique_ptr<WorldModelView> truth_;  // the view, when over a world's ground truth
  const WorldView* view_;
  WorldModel* world_;
  Task task_;  // a copy: reqno may grow at run time
  RobotSpec spec_;
  std::vector<std::string> coalition_;
  RobotState state_;
  RobotCommand cmd_;
  double dt_;
  bool in_place_{true};
  double capacity_;
};

}  // namespace demir
