// Issue 14's measured cases through the runner on the real engines (docs/allocation.md,
// "Livelock and unbounded output"; docs/task_types.md, reqno discovery): each run ends, with a
// clear reason, long before its time limit, and the heavy box of Fig. 2 written with reqno 1 is
// found to need 2 robots, not more, on box2d and on ode.
#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/sim/runner.hpp>

#include "support/checked_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace {

using demir::agent::Event;

bool built(const std::string& world) {
  demir::PluginLoader loader;
  const auto& plugins = loader.plugins();
  return std::any_of(plugins.begin(), plugins.end(),
                     [&](const auto& r) { return r.kind == demir::plugin::Kind::world_model && r.id == world; });
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Shipped config `name` with `from` replaced by `to` in its text (and `mission_from` by
// `mission_to` in its mission's), written as `tag` in the build tree (one file per test: ctest
// runs them in parallel) with the mission path pointing at the copy.
demir::RunConfig variant(const std::string& tag, const std::string& name, const std::string& from, const std::string& to,
                         const std::string& mission_from = "", const std::string& mission_to = "") {
  const std::string src = DEMIR_SOURCE_DIR;
  const auto dir = std::filesystem::path(DEMIR_SCENARIO_WORK_DIR);
  std::filesystem::create_directories(dir);
  std::string config = read(src + "/configs/" + name + ".yaml"), mission = read(src + "/missions/" + name + ".yaml");
  auto replace = [](std::string& text, const std::string& a, const std::string& b) {
    if (a.empty()) return;
    const auto at = text.find(a);
    ASSERT_NE(at, std::string::npos) << a;
    text.replace(at, a.size(), b);
  };
  replace(config, "../missions/" + name + ".yaml", tag + ".mission.yaml");
  replace(config, from, to);
  replace(mission, mission_from, mission_to);
  std::ofstream(dir / (tag + ".mission.yaml")) << mission;
  std::ofstream(dir / (tag + ".yaml")) << config;
  return demir::load_run_config((dir / (tag + ".yaml")).string());
}

std::size_t count(const std::vector<Event>& events, const std::string& type, const std::string& reason_part = "") {
  return static_cast<std::size_t>(std::count_if(events.begin(), events.end(), [&](const Event& e) {
    return e.type == type && e.reason.find(reason_part) != std::string::npos;
  }));
}

// Every run is checked by the invariant checker (support/checked_run.hpp).
demir::sim::RunResult run(const demir::RunConfig& config, std::vector<demir::sim::Failure> failures = {}) {
  demir::PluginLoader loader;
  demir::sim::RunOptions options;
  options.deterministic_summary = true;
  options.failures = std::move(failures);
  return demir::test::run_and_check(config, options, loader, demir::test::test_out_dir("run"));
}

// Fig. 1, seed 1, wheels at 10 rad/s: a robot left holding an item after "stuck while carrying"
// won deliveries of other items and failed each at once ("holding another object"), for ever
// (19 M events in 5 minutes). A robot holding an item is now offered only that item's delivery.
// The measured config kept max_speed 0.15, which those wheels capped at 0.075 m/s without a
// word; box2d now refuses that, so the robots say the 0.075 m/s they drive at.
TEST(Issue14, Fig1SlowWheelsEndsAndNoRobotTakesADeliveryWhileHoldingAnotherItem) {
  if (!built("box2d")) GTEST_SKIP() << "world 'box2d' is not built";
  auto config = variant("fig1_slow_wheels", "paper_fig1", "max_wheel_speed: 20 ", "max_wheel_speed: 10 ");
  for (auto& robot : config.team.robots) robot.max_speed = 0.075;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run(config);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(30));
  EXPECT_NE(r.reason, "time limit");
  EXPECT_EQ(r.reason.find("event log"), std::string::npos) << r.reason;
  EXPECT_EQ(count(r.events, "task_failed", "holding another object"), 0u);
  EXPECT_LT(r.events.size(), 20000u);
  EXPECT_LT(r.end_time, 900.0) << r.reason;
}

// Fig. 3, k2 failing behind the box: its body blocks the only place to push from. k1 was
// re-awarded the push 29-37 times until the time limit; now the robots back off, each failure is
// detected (k3 stood still in front of k2's body: no command, so never "stuck" before), and the
// task the team keeps failing is unachievable.
TEST(Issue14, Fig3WithK2FailedBehindTheBoxEndsUnachievableNamingTheTask) {
  if (!built("box2d")) GTEST_SKIP() << "world 'box2d' is not built";
  auto config = demir::load_run_config(std::string(DEMIR_SOURCE_DIR) + "/configs/paper_fig3.yaml");
  config.seed = 127120768;
  const auto r = run(config, {{"k2", 4.74}});
  EXPECT_FALSE(r.achieved);
  EXPECT_EQ(r.reason.rfind("unachievable: push_box failed 8 times (last: stuck", 0), 0u) << r.reason;
  EXPECT_LT(r.end_time, 300.0);
  // Neither survivor holds the task for long: both fail it, in turns, as their back-offs allow.
  std::set<std::string> failing;
  for (const auto& e : r.events)
    if (e.type == "task_failed") failing.insert(e.robots.begin(), e.robots.end());
  EXPECT_EQ(failing, (std::set<std::string>{"k1", "k3"}));
}

// Fig. 1 with three robots: seed 1 reached the 1800 s limit (a task re-awarded 176 times).
TEST(Issue14, Fig1ThreeRobotsEndsWellBeforeTheTimeLimit) {
  if (!built("box2d")) GTEST_SKIP() << "world 'box2d' is not built";
  const auto config = variant("fig1_three_robots", "paper_fig1", "  - {id: r4, capabilities: [gripper], max_speed: 0.15}\n"
                                            "  - {id: r5, capabilities: [gripper], max_speed: 0.15}\n",
                              "");
  const auto r = run(config);
  EXPECT_NE(r.reason, "time limit");
  EXPECT_LT(r.end_time, 900.0) << r.reason;
  EXPECT_LT(count(r.events, "awarded"), 100u);
}

// Fig. 2's heavy box written with reqno 1: one robot cannot move it, asks for one more, and the
// pair pushes it home. On ode every newcomer asked for yet another robot (1 -> 5, failed): its
// execution asked for one more than the reqno it had started with, the kept member pushed on its
// old lane across the newcomer's, and a stall counted before the coalition grew still counted.
class HeavyBoxReqno : public ::testing::TestWithParam<std::string> {};

TEST_P(HeavyBoxReqno, IsDiscoveredToBeTwo) {
  if (!built(GetParam())) GTEST_SKIP() << "world '" << GetParam() << "' is not built";
  const auto config = variant("fig2_heavy_reqno1_" + GetParam(), "paper_fig2", "  id: box2d", "  id: " + GetParam(), "    reqno: 2\n", "    reqno: 1\n");
  ASSERT_EQ(config.mission.tasks()[static_cast<std::size_t>(config.mission.find("push_heavy"))].reqno(), 1);
  const auto r = run(config);
  ASSERT_TRUE(r.achieved) << r.reason;
  std::vector<std::pair<int, int>> changes;
  for (const auto& e : r.events)
    if (e.type == "reqno_changed" && e.task == "push_heavy") changes.emplace_back(*e.previous, *e.reqno);
  ASSERT_FALSE(changes.empty());
  for (const auto& c : changes) EXPECT_EQ(c, std::make_pair(1, 2));
  const auto achieved = std::find_if(r.events.begin(), r.events.end(),
                                     [](const Event& e) { return e.type == "task_achieved" && e.task == "push_heavy"; });
  ASSERT_NE(achieved, r.events.end());
  EXPECT_EQ(achieved->robots.size(), 2u);
}

// Idle robots standing round a single robot's work location (where their last task ended, or
// where they failed this one as stuck) keep the robot that comes to do it farther than the
// 0.02 m tolerance (one alone is shoved aside, three hold each other): each comer failed the
// task as stuck until it was declared unachievable (campaign seed 1, box2d: run9263, run7173,
// run1084, run5813). The idle robots now step aside.
TEST(Issue14, AnIdleRobotByAWorkLocationMakesWayForTheRobotThatDoesIt) {
  if (!built("box2d")) GTEST_SKIP() << "world 'box2d' is not built";
  const auto dir = std::filesystem::path(DEMIR_SCENARIO_WORK_DIR);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "make_way.mission.yaml") << R"(
mission: {name: make_way}
arena: {size: [2, 2], walls: true}
tasks:
  - {id: t1, type: work, reqcap: [laser], relinfo: {duration: 2, location: [1.0, 1.0]}}
)";
  std::ofstream(dir / "make_way.yaml") << R"(
mission: make_way.mission.yaml
team:
  - {id: r1, capabilities: [camera], max_speed: 0.075, start: {position: [1.0, 1.04], heading: 0}}
  - {id: r2, capabilities: [camera], max_speed: 0.075, start: {position: [1.04, 0.97], heading: 0}}
  - {id: r3, capabilities: [camera], max_speed: 0.075, start: {position: [0.96, 0.97], heading: 0}}
  - {id: r4, capabilities: [laser], max_speed: 0.075, start: {position: [1.0, 0.4], heading: 1.5708}}
world: box2d
time_limit: 300
)";
  const auto r = run(demir::load_run_config((dir / "make_way.yaml").string()));
  EXPECT_TRUE(r.achieved) << r.reason;
  EXPECT_EQ(count(r.events, "task_failed"), 0u);
  EXPECT_LT(r.end_time, 40.0);
}

INSTANTIATE_TEST_SUITE_P(Worlds, HeavyBoxReqno, ::testing::Values("box2d", "ode"));

}  // namespace
