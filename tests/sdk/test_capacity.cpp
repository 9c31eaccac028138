// Consumable capacity end to end, through the real agents and runner: a robot spends a task's
// reqcs when its share is done, stops taking (selecting, bidding for) tasks it cannot afford,
// and takes them again once a `recharge` task (examples/recharge_task, built here) gives the
// capacity back through Progress::capacity_delta.
#include "support/checked_run.hpp"

#include <demir/config/run_config.hpp>
#include <demir/execution/world_execution_context.hpp>
#include <demir/sim/runner.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

namespace {

demir::PluginLoader& loader() {
  static demir::PluginLoader l = [] {
    auto path = demir::PluginLoader::default_search_path();
    path.insert(path.begin(), DEMIR_EXAMPLE_PLUGIN_DIR);
    return demir::PluginLoader(path);
  }();
  return l;
}

demir::RunConfig config(const std::string& name, const std::string& tasks, double time_limit = 300) {
  const auto dir = std::filesystem::path(DEMIR_CAPACITY_WORK_DIR);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (name + ".mission.yaml")) << "arena: {size: [2, 2]}\ntasks:\n" << tasks;
  std::ofstream(dir / (name + ".yaml"))
      << "mission: " << name << ".mission.yaml\n"
      << "team:\n  - {id: r1, capabilities: [camera], capacity: 2, start: {position: [0.2, 0.2], heading: 0.0}}\n"
      << "world: kinematic\ntransport: ideal\ntie_break: gpr\nseed: 1\ntime_step: 0.05\ntime_limit: " << time_limit << "\n";
  return demir::load_run_config((dir / (name + ".yaml")).string());
}

const std::string kWorks =
    "  - {id: w1, type: work, reqcap: camera, reqcs: 1, relinfo: {duration: 1, location: [0.4, 0.3]}}\n"
    "  - {id: w2, type: work, reqcap: camera, reqcs: 1, relinfo: {duration: 1, location: [0.6, 0.3]}}\n"
    "  - {id: w3, type: work, reqcap: camera, reqcs: 1, relinfo: {duration: 1, location: [0.8, 0.3]}}\n";
// Far from the work, so the robot would never choose it while it can afford the work.
const std::string kCharge = "  - {id: charge, type: recharge, relinfo: {station: [1.8, 1.8]}}\n";

double first(const demir::sim::RunResult& r, const std::string& type, const std::string& task) {
  for (const auto& e : r.events)
    if (e.type == type && e.task == task) return e.t;
  return -1.0;
}
int count(const demir::sim::RunResult& r, const std::string& type, const std::string& task) {
  return static_cast<int>(std::count_if(r.events.begin(), r.events.end(),
                                        [&](const auto& e) { return e.type == type && e.task == task; }));
}

TEST(Capacity, ARobotThatRanOutRechargesAndThenTakesTheRest) {
  demir::sim::RunOptions opt;
  const auto r = demir::test::run_and_check(config("recharge_between", kWorks + kCharge), opt, loader(), demir::test::test_out_dir("run"));
  ASSERT_TRUE(r.achieved) << r.reason;
  std::vector<std::pair<double, std::string>> done;
  for (const auto& t : {"w1", "w2", "w3", "charge"}) done.emplace_back(first(r, "task_achieved", t), t);
  std::sort(done.begin(), done.end());
  // Two works (capacity 2, reqcs 1 each), then the far charger, then the third work.
  EXPECT_EQ(done[2].second, "charge") << "achieved order: " << done[0].second << ", " << done[1].second << ", "
                                      << done[2].second << ", " << done[3].second;
  const std::string third = done[3].second;
  EXPECT_GE(first(r, "task_started", third), first(r, "task_achieved", "charge"));
  EXPECT_EQ(count(r, "task_started", "charge"), 1);
}

TEST(Capacity, WithoutARechargeTheTaskItCannotAffordIsNeverTaken) {
  demir::sim::RunOptions opt;
  const auto r = demir::test::run_and_check(config("no_recharge", kWorks, 60), opt, loader(), demir::test::test_out_dir("run"));
  EXPECT_FALSE(r.achieved);
  EXPECT_EQ(r.tasks_achieved, 2u);
  int started = 0;
  for (const auto& t : {"w1", "w2", "w3"}) started += count(r, "task_started", t);
  EXPECT_EQ(started, 2) << "a third work was begun with no capacity left";
}

TEST(Capacity, TheExampleMissionIsAchievedWithinEachRobotsCharge) {
  const auto cfg = demir::load_run_config(DEMIR_SOURCE_DIR "/examples/recharge_task/config.yaml");
  demir::sim::RunOptions opt;
  const auto r = demir::test::run_and_check(cfg, opt, loader(), demir::test::test_out_dir("run"));
  ASSERT_TRUE(r.achieved) << r.reason;
  // Replay each robot's charge from the events: it never begins a work it cannot afford.
  std::map<std::string, double> charge;
  for (const auto& robot : cfg.team.robots) charge[robot.id] = robot.capacity;
  int recharges = 0;
  for (const auto& e : r.events) {
    const auto* t = cfg.mission.find(e.task) >= 0 ? &cfg.mission.tasks()[static_cast<std::size_t>(cfg.mission.find(e.task))] : nullptr;
    if (t == nullptr || e.robots.size() != 1) continue;
    const auto& robot = e.robots.front();
    if (e.type == "task_started" && t->type == "work") {
      EXPECT_LE(t->reqcs, charge[robot]) << robot << " began " << t->id << " at " << e.t << " s";
    }
    if (e.type == "task_achieved" && t->type == "work") charge[robot] -= t->reqcs;
    if (e.type == "task_achieved" && t->type == "recharge") {
      const double amount = t->relinfo.number("amount", std::numeric_limits<double>::infinity(), "capacity units");
      charge[robot] = std::min(charge[robot] + amount, cfg.team.find(robot)->capacity);
      ++recharges;
    }
  }
  EXPECT_EQ(recharges, 2);
}

TEST(Capacity, TheContextClampsWhatAnExecutionGivesBack) {
  demir::Scenario scenario;
  const demir::ScenarioView view(scenario);
  demir::RobotSpec spec;
  spec.id = "r";
  spec.capacity = 10;
  demir::WorldExecutionContext ctx(view, demir::Task{}, spec, {"r"}, 0.1);
  EXPECT_DOUBLE_EQ(ctx.capacity(), 10.0);
  EXPECT_DOUBLE_EQ(ctx.change_capacity(-4), 6.0);
  EXPECT_DOUBLE_EQ(ctx.change_capacity(-100), 0.0);  // never below empty
  EXPECT_DOUBLE_EQ(ctx.change_capacity(std::nan("")), 0.0);
  EXPECT_DOUBLE_EQ(ctx.change_capacity(3), 3.0);
  EXPECT_DOUBLE_EQ(ctx.change_capacity(std::numeric_limits<double>::infinity()), 10.0);  // fills up
  EXPECT_DOUBLE_EQ(ctx.change_capacity(5), 10.0);  // never above full
}

}  // namespace
