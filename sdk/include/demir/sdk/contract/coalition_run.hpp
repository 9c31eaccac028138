#pragma once
// Executes one task with a coalition on a WorldModel, with no agents and no network: each
// member gets its own TaskExecution and a WorldExecutionContext over the world's ground truth, and
// the gathering handshake is done here (all members in place at one tick → true from then on),
// as the agents do it in a run. What a contract suite needs to drive TaskType::start → step.
#include <demir/execution/world_execution_context.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/interfaces/world_model.hpp>

#include <algorithm>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace demir {
// GoogleTest prints a status by this name (found by argument-dependent lookup).
inline void PrintTo(Progress::Status s, std::ostream* os) {
  *os << (s == Progress::Status::achieved ? "achieved" : s == Progress::Status::failed ? "failed" : "running");
}
}  // namespace demir

namespace demir::contract {

// A team that can staff `task`: robots r1..rN, each filling one slot, with the slot's
// capabilities and whatever the type always requires.
inline Team team_for(const Task& task, const TaskType& type) {
  Team team;
  const auto extra = type.required_capabilities();
  int n = 0;
  auto add = [&](const std::vector<std::string>& caps) {
    RobotSpec r;
    r.id = "r" + std::to_string(++n);
    std::set<std::string> all(caps.begin(), caps.end());
    all.insert(extra.begin(), extra.end());
    r.capabilities.assign(all.begin(), all.end());
    team.robots.push_back(std::move(r));
  };
  if (task.slots.empty()) add({});
  for (const auto& s : task.slots)
    for (int i = 0; i < s.count; ++i) add(s.capabilities);
  return team;
}

class CoalitionRun {
 public:
  // `world` must have been set up with `team`; every robot of the team is a member.
  CoalitionRun(const TaskType& type, const Task& task, WorldModel& world, const Scenario& scenario, const Team& team,
               double dt)
      : world_(world), dt_(dt) {
    std::vector<std::string> ids;
    for (const auto& r : team.robots) ids.push_back(r.id);
    for (const auto& r : team.robots) {
      members_.push_back({std::make_unique<WorldExecutionContext>(world, scenario, task, r, ids, dt), nullptr, {}});
      members_.back().ctx->set_coalition_in_place(false);
    }
    for (auto& m : members_) m.exec = type.start(task, *m.ctx);
  }

  // Members point into this object.
  CoalitionRun(const CoalitionRun&) = delete;
  CoalitionRun& operator=(const CoalitionRun&) = delete;

  [[nodiscard]] bool started() const {
    return std::all_of(members_.begin(), members_.end(), [](const Member& m) { return m.exec != nullptr; });
  }

  // Before the first step: each member's fresh execution takes up `saved` (as saved() gave it,
  // one state per member in the team's order). Whether each member's restore() accepted it.
  std::vector<bool> restore(const std::vector<std::string>& saved) {
    std::vector<bool> ok;
    for (std::size_t k = 0; k < members_.size(); ++k)
      ok.push_back(k < saved.size() && members_[k].exec->restore(saved[k]));
    return ok;
  }

  // One tick: every member steps on the state after the last world step, then the world steps.
  // Achieved once every member reports achieved; failed as soon as one does.
  Progress::Status step() {
    bool all_in_place = true, all_achieved = true;
    for (auto& m : members_) {
      m.ctx->refresh();
      m.last = m.exec->step(*m.ctx);
      m.ctx->change_capacity(m.last.capacity_delta);  // as the agent's executor does
      if (m.last.status == Progress::Status::failed) {
        failed_ = true;
        failed_detail_ = m.last.detail;
      }
      all_in_place = all_in_place && (m.last.in_place || m.last.status == Progress::Status::achieved);
      all_achieved = all_achieved && m.last.status == Progress::Status::achieved;
    }
    if (all_in_place && !in_place_) {
      in_place_ = true;
      for (auto& m : members_) m.ctx->set_coalition_in_place(true);
    }
    world_.step(dt_);
    if (failed_) return Progress::Status::failed;
    return all_achieved ? Progress::Status::achieved : Progress::Status::running;
  }

  // Steps until achieved or failed, or until `limit` s of simulated time have passed.
  Progress::Status run(double limit) {
    const double end = world_.time() + limit;
    Progress::Status s = Progress::Status::running;
    while (s == Progress::Status::running && world_.time() < end - dt_ * 1e-6) s = step();
    return s;
  }

  [[nodiscard]] std::vector<std::string> saved() const {
    std::vector<std::string> out;
    for (const auto& m : members_) out.push_back(m.exec->save());
    return out;
  }
  [[nodiscard]] std::vector<Progress> progress() const {
    std::vector<Progress> out;
    for (const auto& m : members_) out.push_back(m.last);
    return out;
  }
  // Each member's capacity, after every capacity_delta its execution reported.
  [[nodiscard]] std::vector<double> capacities() const {
    std::vector<double> out;
    for (const auto& m : members_) out.push_back(m.ctx->capacity());
    return out;
  }
  [[nodiscard]] bool coalition_in_place() const { return in_place_; }
  [[nodiscard]] const std::string& failure() const { return failed_detail_; }

 private:
  struct Member {
    std::unique_ptr<WorldExecutionContext> ctx;
    std::unique_ptr<TaskExecution> exec;
    Progress last;
  };
  WorldModel& world_;
  double dt_;
  bool in_place_{false};
  std::vector<Member> members_;
  bool failed_{false};
  std::string failed_detail_;
};

}  // namespace demir::contract
