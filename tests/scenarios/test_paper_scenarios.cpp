// The paper's scenarios (configs/paper_fig*.yaml) run end to end with the runner on box2d and
// ode (each skipped with a message when its plugin is not built): achieved, and the constraints the figures show hold in the event log.
#include "support/checked_run.hpp"

#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/sim/runner.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <tuple>

namespace {

using demir::agent::Event;

struct Scenario : ::testing::TestWithParam<std::string> {
  demir::sim::RunResult run(const std::string& name) {
    demir::PluginLoader loader;
    auto config = demir::load_run_config(std::string(DEMIR_SOURCE_DIR) + "/configs/" + name + ".yaml");
    config.world.id = GetParam();
    demir::sim::RunOptions options;
    options.deterministic_summary = true;
    return demir::test::run_and_check(config, options, loader, demir::test::test_out_dir(name));
  }
  [[nodiscard]] bool skip() {
    demir::PluginLoader loader;
    for (const auto& r : loader.plugins())
      if (r.kind == demir::plugin::Kind::world_model && r.id == GetParam()) return false;
    return true;
  }
};

const Event* first(const std::vector<Event>& events, const std::string& type, const std::string& task) {
  const auto it = std::find_if(events.begin(), events.end(), [&](const Event& e) { return e.type == type && e.task == task; });
  return it == events.end() ? nullptr : &*it;
}

const Event* last(const std::vector<Event>& events, const std::string& type, const std::string& task) {
  const auto it = std::find_if(events.rbegin(), events.rend(), [&](const Event& e) { return e.type == type && e.task == task; });
  return it == events.rend() ? nullptr : &*it;
}

TEST_P(Scenario, Fig3PushThenCarryThenInspect) {
  if (skip()) GTEST_SKIP() << "world '" << GetParam() << "' is not built";
  const auto r = run("paper_fig3");
  ASSERT_TRUE(r.achieved) << r.reason;
  const auto* pushed = last(r.events, "task_achieved", "push_box");
  const auto* carry_start = first(r.events, "task_started", "carry");
  const auto* carried = last(r.events, "task_achieved", "carry");
  const auto* inspect_start = first(r.events, "task_started", "inspect_dock");
  ASSERT_TRUE(pushed && carry_start && carried && inspect_start);
  EXPECT_GE(carry_start->t, pushed->t);
  EXPECT_GE(inspect_start->t, carried->t) << "inspect must start after the carry ends";
  // Only gripper robots carry, only the camera robot inspects.
  for (const auto& id : carried->robots) EXPECT_TRUE(id == "k1" || id == "k2") << id;
  EXPECT_EQ(inspect_start->robots, std::vector<std::string>{"k3"});
}

TEST_P(Scenario, Fig2HeavyBoxIsPushedByTwoAtOnce) {
  if (skip()) GTEST_SKIP() << "world '" << GetParam() << "' is not built";
  const auto r = run("paper_fig2");
  ASSERT_TRUE(r.achieved) << r.reason;
  EXPECT_EQ(r.tasks_achieved, 4u);
  const auto* started = last(r.events, "task_started", "push_heavy");
  const auto* achieved = last(r.events, "task_achieved", "push_heavy");
  ASSERT_TRUE(started && achieved);
  EXPECT_EQ(started->robots.size(), 2u);
  EXPECT_EQ(achieved->robots, started->robots) << "the same two pushed it together to the end";
  for (const char* d : {"deliver_a", "deliver_b"}) {
    const auto* e = last(r.events, "task_achieved", d);
    ASSERT_TRUE(e) << d;
    for (const auto& id : e->robots) EXPECT_TRUE(id == "r1" || id == "r2") << d << " carried by " << id;
  }
}

// Fig. 1 on both engines, for three seeds (the robots' random starts): each item must be found
// and delivered even when a passing robot knocked it away unseen or, on ode, it crept off.
struct Fig1 : ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(Fig1, TwentyItemsDeliveredToTheCentre) {
  const auto& [world, seed] = GetParam();
  demir::PluginLoader loader;
  const auto& plugins = loader.plugins();
  if (std::none_of(plugins.begin(), plugins.end(), [&](const auto& r) { return r.kind == demir::plugin::Kind::world_model && r.id == world; }))
    GTEST_SKIP() << "world '" << world << "' is not built";
  auto config = demir::load_run_config(std::string(DEMIR_SOURCE_DIR) + "/configs/paper_fig1.yaml");
  config.world.id = world;
  config.seed = static_cast<std::uint64_t>(seed);
  demir::sim::RunOptions options;
  options.deterministic_summary = true;
  const auto r = demir::test::run_and_check(config, options, loader, demir::test::test_out_dir("fig1"));
  ASSERT_TRUE(r.achieved) << r.reason << " (" << r.tasks_achieved << " of " << r.tasks_total << ")";
  EXPECT_EQ(r.tasks_achieved, 20u);
  for (const auto& e : r.events)
    if (e.type == "task_achieved") {
      EXPECT_EQ(e.robots.size(), 1u) << e.task << ": one gripper robot carries an item";
    }
}

INSTANTIATE_TEST_SUITE_P(Worlds, Scenario, ::testing::Values("box2d", "ode"));
INSTANTIATE_TEST_SUITE_P(WorldsAndSeeds, Fig1, ::testing::Combine(::testing::Values("box2d", "ode"), ::testing::Values(1, 2, 3)));

}  // namespace
