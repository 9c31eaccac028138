#pragma once
// A small driver for task executions: one WorldExecutionContext per robot over a WorldModel
// made by the plugin loader, answering object poses from ground truth, and the gathering
// handshake done as the agents do it (the coalition is in place once every member has said so).
#include <demir/execution/world_execution_context.hpp>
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
    std::vector<std::unique_ptr<WorldExecutionContext>> ctx;
    std::vector<std::unique_ptr<TaskExecution>> ex;
    for (const auto& id : members) {
      ctx.push_back(std::make_unique<WorldExecutionContext>(*world_, scenario_, task, *team_.find(id), members, dt_));
      ctx.back()->set_coalition_in_place(!gather);
      ctx.back()->set_declared_objects(stale_beliefs);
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
        for (auto& c : ctx) c->set_coalition_in_place(true);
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
