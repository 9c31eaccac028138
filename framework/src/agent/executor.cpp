#include <demir/agent/executor.hpp>

namespace demir::agent {

Executor::Executor(const TaskType& type, const Task& task, const RobotSpec& spec, const BeliefView& view,
                   std::vector<std::string> coalition)
    : type_(type), task_(task), spec_(spec), view_(view), coalition_(std::move(coalition)) {}

Progress Executor::step(const RobotState& state, double dt) {
  state_ = state;
  dt_ = dt;
  cmd_ = RobotCommand{};  // an execution that gives no command stands still
  if (!exec_) {
    exec_ = type_.start(task_, *this);
    if (!exec_) return Progress{Progress::Status::failed, 0.0, 0, "task type returned no execution", false};
  }
  return exec_->step(*this);
}

}  // namespace demir::agent
