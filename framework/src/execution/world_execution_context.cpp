#include <demir/execution/world_execution_context.hpp>

#include <algorithm>
#include <cmath>

namespace demir {

WorldExecutionContext::WorldExecutionContext(WorldModel& world, const Scenario& scenario, Task task, RobotSpec spec,
                                             std::vector<std::string> coalition, double dt)
    : truth_(std::make_unique<WorldModelView>(world, scenario)), view_(truth_.get()), world_(&world),
      task_(std::move(task)), spec_(std::move(spec)), dt_(dt), capacity_(spec_.capacity) {
  set_coalition(std::move(coalition));
  refresh();
}

WorldExecutionContext::WorldExecutionContext(const WorldView& view, Task task, RobotSpec spec,
                                             std::vector<std::string> coalition, double dt, WorldModel* world)
    : view_(&view), world_(world), task_(std::move(task)), spec_(std::move(spec)), dt_(dt), capacity_(spec_.capacity) {
  set_coalition(std::move(coalition));
  refresh();
}

void WorldExecutionContext::refresh() {
  cmd_ = RobotCommand{};
  if (world_ == nullptr) return;
  state_ = world_->robot(spec_.id);
  world_->command(spec_.id, cmd_);
}

void WorldExecutionContext::set_state(const RobotState& state) {
  state_ = state;
  cmd_ = RobotCommand{};
}

void WorldExecutionContext::set_coalition(std::vector<std::string> members) {
  std::sort(members.begin(), members.end());
  coalition_ = std::move(members);
}

void WorldExecutionContext::set_declared_objects(bool v) {
  if (truth_) truth_->set_declared_objects(v);
}

double WorldExecutionContext::change_capacity(double delta) {
  if (std::isnan(delta)) return capacity_;
  set_capacity(capacity_ + delta);
  return capacity_;
}

void WorldExecutionContext::set_capacity(double curcs) {
  if (std::isnan(curcs)) return;
  capacity_ = std::clamp(curcs, 0.0, spec_.capacity);
}

void WorldExecutionContext::command(const RobotCommand& cmd) {
  cmd_ = cmd;
  if (world_ != nullptr) world_->command(spec_.id, cmd);
}

}  // namespace demir
