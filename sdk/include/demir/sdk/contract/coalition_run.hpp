#pragma once
// Executes one task with a coalition on a WorldModel, with no agents and no network: each
// member gets its own TaskExecution and an ExecutionContext over the world's ground truth, and
// the gathering handshake is done here (all members in place at one tick → true from then on),
// as the agents do it in a run. What a contract suite needs to drive TaskType::start → step.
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

class WorldExecutionContext final : public ExecutionContext {
 public:
  WorldExecutionContext(WorldModel& world, const Scenario& scenario, const Task& task, const RobotSpec& spec,
                        const std::vector<std::string>& coalition, const bool& in_place, double dt)
      : world_(world), scenario_(scenario), task_(task), spec_(spec), coalition_(coalition), in_place_(in_place),
        dt_(dt), spatial_(world.features().spatial) {}

  void refresh() { state_ = world_.robot(spec_.id); }

  [[nodiscard]] const Scenario& scenario() const override { return scenario_; }
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override { return world_.object_pose(id); }
  [[nodiscard]] double now() const override { return world_.time(); }
  [[nodiscard]] bool spatial() const override { return spatial_; }
  [[nodiscard]] const Task& task() const override { return task_; }
  [[nodiscard]] const std::string& self() const override { return spec_.id; }
  [[nodiscard]] const std::vector<std::string>& coalition() const override { return coalition_; }
  [[nodiscard]] const RobotSpec& spec() const override { return spec_; }
  [[nodiscard]] const RobotState& state() const override { return state_; }
  [[nodiscard]] double dt() const override { return dt_; }
  void command(const RobotCommand& cmd) override { world_.command(spec_.id, cmd); }
  [[nodiscard]] bool coalition_in_place() const override { return in_place_; }

 private:
  WorldModel& world_;
  const Scenario& scenario_;
  const Task& task_;
  const RobotSpec& spec_;
  const std::vector<std::string>& coalition_;
  const bool& in_place_;
  double dt_;
  bool spatial_;
  RobotState state_;
};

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
    for (const auto& r : team.robots) ids_.push_back(r.id);
    std::sort(ids_.begin(), ids_.end());
    for (const auto& r : team.robots)
      members_.push_back({std::make_unique<WorldExecutionContext>(world, scenario, task, r, ids_, in_place_, dt), nullptr,
                          {}});
    for (auto& m : members_) {
      m.ctx->refresh();
      m.exec = type.start(task, *m.ctx);
    }
  }

  // Members point into this object.
  CoalitionRun(const CoalitionRun&) = delete;
  CoalitionRun& operator=(const CoalitionRun&) = delete;

  [[nodiscard]] bool started() const {
    return std::all_of(members_.begin(), members_.end(), [](const Member& m) { return m.exec != nullptr; });
  }

  // One tick: every member steps on the state after the last world step, then the world steps.
  // Achieved once every member reports achieved; failed as soon as one does.
  Progress::Status step() {
    bool all_in_place = true, all_achieved = true;
    for (auto& m : members_) {
      m.ctx->refresh();
      m.last = m.exec->step(*m.ctx);
      if (m.last.status == Progress::Status::failed) {
        failed_ = true;
        failed_detail_ = m.last.detail;
      }
      all_in_place = all_in_place && (m.last.in_place || m.last.status == Progress::Status::achieved);
      all_achieved = all_achieved && m.last.status == Progress::Status::achieved;
    }
    if (all_in_place) in_place_ = true;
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
  std::vector<std::string> ids_;
  std::vector<Member> members_;
  bool failed_{false};
  std::string failed_detail_;
};

}  // namespace demir::contract
