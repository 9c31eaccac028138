// The campaign generator: deterministic per (seed, index), within its documented ranges,
// every run valid for `demir run`, capacity never binding, and the time bound as documented.
#include <demir/campaign/generator.hpp>
#include <demir/campaign/run_files.hpp>
#include <demir/campaign/time_bound.hpp>
#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

namespace {

using demir::campaign::generate;
using demir::campaign::GeneratorOptions;

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / "demir_campaign_tests" / name;
}

TEST(CampaignGenerator, ARunIsAFunctionOfTheSeedAndItsIndexAlone) {
  const GeneratorOptions o;
  for (std::size_t i : {0u, 1u, 17u}) {
    const auto a = generate(7, i, o), b = generate(7, i, o);
    EXPECT_EQ(demir::campaign::config_yaml(a), demir::campaign::config_yaml(b));
    EXPECT_EQ(demir::campaign::mission_yaml(a), demir::campaign::mission_yaml(b));
  }
  EXPECT_NE(demir::campaign::mission_yaml(generate(7, 1, o)), demir::campaign::mission_yaml(generate(7, 2, o)));
  EXPECT_NE(demir::campaign::mission_yaml(generate(7, 1, o)), demir::campaign::mission_yaml(generate(8, 1, o)));
}

TEST(CampaignGenerator, RunsStayInTheirRangesAndCoverEveryCondition) {
  GeneratorOptions o;
  o.max_tasks = 5;
  o.max_robots = 4;
  std::set<std::string> worlds, radios;
  std::size_t failing = 0, multi_slot = 0, with_deps = 0, with_reqcs = 0;
  const std::size_t n = 600;
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = generate(3, i, o);
    worlds.insert(s.world);
    radios.insert(s.radio.kind);
    ASSERT_GE(s.tasks.size(), 1u);
    ASSERT_LE(s.tasks.size(), 5u);
    ASSERT_GE(s.robots.size(), 2u);
    ASSERT_LE(s.robots.size(), 4u);
    EXPECT_LT(s.failures.size(), s.robots.size());  // someone survives
    std::set<std::string> victims;
    for (const auto& f : s.failures) {
      EXPECT_TRUE(victims.insert(f.robot).second) << "a robot fails twice";
      EXPECT_GE(f.at, 0.0);
    }
    failing += s.failures.empty() ? 0 : 1;
    EXPECT_GE(s.radio.loss, 0.0);
    EXPECT_LE(s.radio.loss, 0.3);
    EXPECT_LE(s.radio.latency, 1.0);
    EXPECT_LE(s.radio.jitter, 0.5);
    EXPECT_LE(s.radio.duplicate, 0.1);
    if (s.radio.kind == "range" || s.radio.kind == "mixed") {
      EXPECT_GT(s.radio.range, 0.0);
      EXPECT_LE(s.radio.range, std::hypot(s.arena_x, s.arena_y) + 0.01);
    } else {
      EXPECT_EQ(s.radio.range, 0.0);
    }
    for (const auto& t : s.tasks) {
      multi_slot += t.slots.size() > 1 ? 1 : 0;
      with_deps += t.deps.empty() ? 0 : 1;
      with_reqcs += t.reqcs > 0 ? 1 : 0;
      EXPECT_GT(t.x, 0.0);
      EXPECT_LT(t.x, s.arena_x);
      EXPECT_GT(t.y, 0.0);
      EXPECT_LT(t.y, s.arena_y);
    }
    // Capacity never binds: every robot can pay for all the tasks it can afford at all.
    for (const auto& r : s.robots) {
      double sum = 0;
      for (const auto& t : s.tasks)
        if (t.reqcs <= r.capacity) sum += t.reqcs;
      EXPECT_LE(sum, r.capacity) << s.id << " " << r.id;
    }
    EXPECT_GE(s.time_limit, demir::campaign::time_bound(s) - 1e-9);
  }
  EXPECT_EQ(worlds, (std::set<std::string>{"kinematic", "abstract", "box2d"}));
  EXPECT_EQ(radios, (std::set<std::string>{"ideal", "clean", "loss", "delay", "range", "mixed"}));
  EXPECT_GT(failing, n / 3);
  EXPECT_LT(failing, 2 * n / 3);
  EXPECT_GT(multi_slot, 0u);
  EXPECT_GT(with_deps, 0u);
  EXPECT_GT(with_reqcs, 0u);
}

TEST(CampaignGenerator, OptionsRestrictWhatIsDrawn) {
  GeneratorOptions o;
  o.worlds = {"abstract"};
  o.radios = {"ideal", "loss"};
  o.failure_share = 0.0;
  for (std::size_t i = 0; i < 100; ++i) {
    const auto s = generate(1, i, o);
    EXPECT_EQ(s.world, "abstract");
    EXPECT_TRUE(s.radio.kind == "ideal" || s.radio.kind == "loss");
    EXPECT_TRUE(s.failures.empty());
  }
  o.worlds = {"kinematic", "mars"};
  EXPECT_THROW(demir::campaign::check(o), std::invalid_argument);
  o.worlds = {"kinematic"};
  o.max_tasks = 0;
  EXPECT_THROW(demir::campaign::check(o), std::invalid_argument);
}

// Every generated run is one `demir run` accepts: its files load and validate (staffing by the
// whole team included), with the values the spec holds.
TEST(CampaignGenerator, EveryRunsFilesLoadAndValidate) {
  const GeneratorOptions o;
  demir::PluginLoader loader;
  for (std::size_t i = 0; i < 150; ++i) {
    const auto s = generate(11, i, o);
    const auto path = demir::campaign::write_run_files(s, scratch(s.id));
    demir::RunConfig cfg;
    try {
      cfg = demir::load_run_config(path.string());
      (void)demir::validate_plugins(cfg, loader);
    } catch (const demir::InputErrors& e) {
      FAIL() << s.id << ": " << e.what();
    }
    ASSERT_EQ(cfg.mission.size(), s.tasks.size());
    ASSERT_EQ(cfg.team.robots.size(), s.robots.size());
    EXPECT_EQ(cfg.world.id, s.world);
    EXPECT_EQ(cfg.transport.id, s.radio.kind == "ideal" ? "ideal" : "zmq_radio");
    EXPECT_EQ(cfg.failures.size(), s.failures.size());
    EXPECT_EQ(cfg.seed, s.seed);
    EXPECT_DOUBLE_EQ(cfg.time_limit, s.time_limit);
    for (std::size_t k = 0; k < s.tasks.size(); ++k) {
      EXPECT_EQ(cfg.mission.tasks()[k].reqno(), [&] {
        int n = 0;
        for (const auto& sl : s.tasks[k].slots) n += sl.count;
        return n;
      }());
      EXPECT_DOUBLE_EQ(cfg.mission.tasks()[k].reqcs, s.tasks[k].reqcs);
    }
  }
}

TEST(CampaignTimeBound, IsTheDocumentedSerialScheduleDoubled) {
  demir::campaign::RunSpec s;
  s.world = "kinematic";
  s.arena_x = 3;
  s.arena_y = 4;  // diagonal 5 m
  s.robots = {{"r1", {}, 1e9, 0.5}, {"r2", {}, 1e9, 0.25}};
  s.tasks = {{"t1", {{{}, 1}}, {}, 2.0, 1, 1, 0}, {"t2", {{{}, 1}}, {"t1"}, 3.0, 1, 1, 0}};
  s.radio.latency = 0.5;
  s.radio.jitter = 0.25;
  s.heartbeat_period = 1.0;
  s.failure_timeout = 5.0;
  s.failures = {{"r1", 4.0}, {"r2", 10.0}};
  // N = 3*1 + 6*0.75 + 2 = 9.5; per task d + 5/0.25 + N; B = 2 * (10 + 5 + (2 + 20 + 9.5) + (3 + 20 + 9.5)).
  EXPECT_DOUBLE_EQ(demir::campaign::time_bound(s), 2.0 * (10 + 5 + 31.5 + 32.5));
  s.world = "abstract";  // no travel without space
  EXPECT_DOUBLE_EQ(demir::campaign::time_bound(s), 2.0 * (10 + 5 + 11.5 + 12.5));
}

}  // namespace
