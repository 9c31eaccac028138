#include <demir/agent/executor.hpp>

#include <exception>

namespace demir::agent {

Executor::Executor(const TaskType& type, const Task& task, const RobotSpec& spec, const BeliefView& view,
                   std::vector<std::string> coalition)
    : type_(type), ctx_(view, task, spec, std::move(coalition), 0.0) {
  ctx_.set_coalition_in_place(false);  // the agents' handshake says when
}

Progress Executor::step(const RobotState& state, double dt) {
  ctx_.set_state(state);  // an execution that gives no command stands still
  ctx_.set_dt(dt);
  if (!exec_) {
    exec_ = type_.start(ctx_.task(), ctx_);
    if (!exec_) {
      Progress p;
      p.status = Progress::Status::failed;
      p.detail = "task type returned no execution";
      return p;
    }
    if (!resume_.state.empty()) {
      bool ok = false;
      try {
        ok = exec_->restore(resume_.state);
      } catch (const std::exception&) {
        exec_ = type_.start(ctx_.task(), ctx_);  // the state came from a peer: a throw is a refusal
      }
      if (ok) resumed_ = std::move(resume_);
      resume_ = {};
      if (!exec_) return step(state, dt);  // start() gave nothing this time: reported as above
    }
  }
  const Progress p = exec_->step(ctx_);
  ctx_.change_capacity(p.capacity_delta);
  return p;
}

}  // namespace demir::agent
