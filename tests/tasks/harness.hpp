#pragma once
// A small driver for task executions: one ExecutionContext per robot over a WorldModel made by
// the plugin loader, answering object poses from ground truth, and the gathering handshake
// done as the agents do it (the coalition is in place once every member has said so).
#include <demir/interfaces/task_type.hpp>
#include <demir/interfaces/world_model.hpp>
#include <demir/plugin/loader.hpp>

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace demir::test {

inline Params yaml(const std::string& text, const std::string& file = "mission.yaml") {
  return Params(YAML::Load(text), file);
}

inline RobotSpec robot(const std::string& id, Pose2 start, std::vector<std::string> caps = {}) {
  RobotSpec r;
  r.id = id;
  r.start = start;
  std::sort(caps.begin(), caps.end());
  r.capabilities = std::move(caps);
  return r;
}

// A robot the world places from the seed.
inline RobotSpec unplaced(const std::string& id, std::vector<std::string> caps = {}) {
  RobotSpec r = robot(id, Pose2{}, std::move(caps));
  r.start.reset();
  return r;
}

inline Task task(const std::string& id, const std::string& type, const std::string& relinfo, int reqno = 1) {
  Task t;
  t.id = id;
  t.type = type;
  t.relinfo = yaml(relinfo);
  Slot s;
  s.count = reqno;
  t.slots = {s};
  return t;
}

inline bool has_plugin(PluginLoader& loader, plugin::Kind kind, const std::string& id) {
  for (const auto& r : loader.plugins())
    if (r.kind == kind && r.id == id) return true;
  return false;
}

class Context final : public ExecutionContext {
 public:
  Context(WorldModel& world, const Scenario& scenario, const Task& task, RobotSpec spec, std::vector<std::string> coalition,
          double dt, const bool* gathered)
      : world_(world), scenario_(scenario), task_(task), spec_(std::move(spec)), coalition_(std::move(coalition)), dt_(dt),
        gathered_(gathered) {
    refresh();
  }
  [[nodiscard]] const Scenario& scenario() const override { return scenario_; }
  // Ground truth, or (stale) what the mission declared, as a camera-less robot's belief stays.
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override {
    if (!stale_) return world_.object_pose(id);
    const auto* o = scenario_.object(id);
    return o ? o->pose : std::nullopt;
  }
  void set_stale(bool stale) { stale_ = stale; }
  [[nodiscard]] double now() const override { return world_.time(); }
  [[nodiscard]] const Task& task() const override { return task_; }
  [[nodiscard]] const std::string& self() const override { return spec_.id; }
  [[nodiscard]] const std::vector<std::string>& coalition() const override { return coalition_; }
  [[nodiscard]] const RobotSpec& spec() const override { return spec_; }
  [[nodiscard]] const RobotState& state() const override { return state_; }
  [[nodiscard]] double dt() const override { return dt_; }
  void command(const RobotCommand& cmd) override { world_.command(spec_.id, cmd); }
  [[nodiscard]] bool coalition_in_place() const override { return gathered_ == nullptr || *gathered_; }
  void refresh() { state_ = world_.robot(spec_.id); }

 private:
  WorldModel& world_;
  const Scenario& scenario_;
  const Task& task_;
  RobotSpec spec_;
  std::vector<std::string> coalition_;
  double dt_;
  const bool* gathered_;
  bool stale_{false};
  RobotState state_;
};

// Runs one task with a coalition until every member reports achieved or failed, or `limit` s.
struct Outcome {
  std::map<std::string, Progress> last;  // each member's last progress
  double time{0.0};                       // s when it ended
  bool all_achieved{false};
  bool any_failed{false};
  double gathered_at{-1.0};  // s when the coalition was first all in place
  std::vector<std::map<std::string, Pose2>> poses;  // robots' poses, every tick
};

class Driver {
 public:
  Driver(std::shared_ptr<WorldModel> world, Scenario scenario, Team team, std::uint64_t seed = 1, double dt = 0.02)
      : world_(std::move(world)), scenario_(std::move(scenario)), team_(std::move(team)), dt_(dt) {
    world_->setup(scenario_, team_, seed);
  }
  WorldModel& world() { return *world_; }
  // Beliefs that never update (no camera anywhere), as in a run of camera-less robots.
  bool stale_beliefs{false};
  const Scenario& scenario() const { return scenario_; }

  // `members`: robot ids (sorted here, as the agents sort coalitions). `on_tick` sees each tick.
  template <class OnTick = void (*)(double)>
  Outcome run(const TaskType& type, const Task& task, std::vector<std::string> members, double limit,
              bool gather = true, OnTick on_tick = [](double) {}) {
    std::sort(members.begin(), members.end());
    bool gathered = false;
    std::vector<std::unique_ptr<Context>> ctx;
    std::vector<std::unique_ptr<TaskExecution>> ex;
    for (const auto& id : members) {
      ctx.push_back(std::make_unique<Context>(*world_, scenario_, task, *team_.find(id), members, dt_, gather ? &gathered : nullptr));
      ctx.back()->set_stale(stale_beliefs);
      ex.push_back(type.start(task, *ctx.back()));
    }
    Outcome out;
    std::map<std::string, bool> in_place, finished;
    while (world_->time() < limit) {
      bool all_done = true;
      for (std::size_t k = 0; k < members.size(); ++k) {
        if (finished[members[k]]) continue;
        ctx[k]->refresh();
        const Progress p = ex[k]->step(*ctx[k]);
        out.last[members[k]] = p;
        if (p.in_place) in_place[members[k]] = true;
        if (p.status != Progress::Status::running) {
          finished[members[k]] = true;
          if (p.status == Progress::Status::failed) out.any_failed = true;
          world_->command(members[k], {});
        } else {
          all_done = false;
        }
      }
      if (!gathered && std::all_of(members.begin(), members.end(), [&](const std::string& m) { return in_place[m]; })) {
        gathered = true;
        out.gathered_at = world_->time();
      }
      if (all_done || out.any_failed) break;
      world_->step(dt_);
      std::map<std::string, Pose2> poses;
      for (const auto& m : members) poses[m] = world_->robot(m).pose;
      out.poses.push_back(std::move(poses));
      on_tick(world_->time());
    }
    out.time = world_->time();
    out.all_achieved = !out.any_failed && std::all_of(members.begin(), members.end(), [&](const std::string& m) {
      return out.last.count(m) && out.last[m].status == Progress::Status::achieved;
    });
    return out;
  }

 private:
  std::shared_ptr<WorldModel> world_;
  Scenario scenario_;
  Team team_;
  double dt_;
};

}  // namespace demir::test
