// A converted PSPLIB instance run end to end (runner, agents, abstract world, work tasks) with
// both selection policies: achieved, no schedule shorter than the proven optimum, no broken
// invariant, and the same events for the same seed.
#include "data_files.hpp"
#include "support/checked_run.hpp"

#include <demir/config/run_config.hpp>
#include <demir/psplib/conversion.hpp>
#include <demir/psplib/optimum.hpp>
#include <demir/sim/runner.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using demir::test::data_path;

demir::RunConfig config_for(const std::string& instance, const std::string& selection) {
  const auto inst = demir::psplib::parse_psplib_file(data_path(instance));
  demir::psplib::ConversionOptions opt;
  opt.selection = selection;
  const std::string name = inst.name + ".yaml";
  return demir::parse_run_config(
      demir::Params(demir::load_yaml_string(demir::psplib::run_config_yaml(inst, opt), name), name));
}

demir::sim::RunResult run(const demir::RunConfig& cfg, const std::filesystem::path& out) {
  demir::sim::RunOptions opt;
  opt.deterministic_summary = true;
  demir::PluginLoader loader;
  return demir::test::run_and_check(cfg, opt, loader, out);
}

class PsplibRun : public ::testing::TestWithParam<std::string> {};

TEST_P(PsplibRun, J301_1ValidScheduleNoShorterThanTheOptimum) {
  const auto cfg = config_for("j301_1.sm", GetParam());
  const auto out = std::filesystem::path(::testing::TempDir()) / ("psplib_" + GetParam());
  const auto r = run(cfg, out);
  ASSERT_TRUE(r.achieved) << r.reason;
  EXPECT_EQ(r.tasks_achieved, 30u);
  const auto optimum = demir::psplib::OptimumTable::parse_file(data_path("j30opt.sm")).makespan("j301_1");
  ASSERT_EQ(optimum, 43);
  // The optimum is proven: a shorter makespan would mean a broken precedence or resource limit.
  EXPECT_GE(r.completion_time, 43.0 - 1e-6);
  EXPECT_LT(r.completion_time, 2.0 * 43.0);  // list scheduling stays far within twice the optimum here
}

INSTANTIATE_TEST_SUITE_P(Policies, PsplibRun, ::testing::Values("dptss", "greedy"));

TEST(PsplibRunDeterminism, SameSeedSameEvents) {
  const auto cfg = config_for("j301_1.sm", "dptss");
  const auto a = run(cfg, std::filesystem::path(::testing::TempDir()) / "psplib_det_a");
  const auto b = run(cfg, std::filesystem::path(::testing::TempDir()) / "psplib_det_b");
  ASSERT_TRUE(a.achieved) << a.reason;
  EXPECT_EQ(a.completion_time, b.completion_time);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i)
    ASSERT_EQ(demir::sim::to_json_line(a.events[i]), demir::sim::to_json_line(b.events[i])) << "event " << i;
}


// `demir bench psplib` builds each instance's config directly; `demir import psplib` writes it
// as YAML. Both must be one config: the same fields, and the same run event for event.
TEST(PsplibRunConfig, DirectConfigEqualsItsYaml) {
  for (const std::string traffic : {"lean", "legacy"})
    for (const std::string instance : {"j301_1.sm", "j3048_10.sm"}) {
      SCOPED_TRACE(instance + " " + traffic);
      const auto inst = demir::psplib::parse_psplib_file(data_path(instance));
      demir::psplib::ConversionOptions opt;
      opt.traffic = traffic;
      opt.seed = 7;
      const auto direct = demir::psplib::run_config(inst, opt);
      const std::string name = inst.name + ".yaml";
      const auto read = demir::parse_run_config(
          demir::Params(demir::load_yaml_string(demir::psplib::run_config_yaml(inst, opt), name), name));
      EXPECT_EQ(direct.name, read.name);
      EXPECT_EQ(direct.seed, read.seed);
      EXPECT_EQ(direct.time_step, read.time_step);
      EXPECT_EQ(direct.time_limit, read.time_limit);
      EXPECT_EQ(direct.selection, read.selection);
      EXPECT_EQ(direct.world.id, read.world.id);
      EXPECT_EQ(direct.transport.id, read.transport.id);
      EXPECT_EQ(direct.tie_break.id, read.tie_break.id);
      EXPECT_EQ(direct.agent.heartbeat_period, read.agent.heartbeat_period);
      EXPECT_EQ(direct.agent.failure_timeout, read.agent.failure_timeout);
      EXPECT_EQ(direct.agent.periodic_statuses, read.agent.periodic_statuses);
      EXPECT_EQ(direct.agent.defer_announce, read.agent.defer_announce);
      ASSERT_EQ(direct.team.robots.size(), read.team.robots.size());
      for (std::size_t r = 0; r < direct.team.robots.size(); ++r) {
        EXPECT_EQ(direct.team.robots[r].id, read.team.robots[r].id);
        EXPECT_EQ(direct.team.robots[r].capabilities, read.team.robots[r].capabilities);
      }
      ASSERT_EQ(direct.mission.size(), read.mission.size());
      for (std::size_t t = 0; t < direct.mission.size(); ++t) {
        const auto& a = direct.mission.tasks()[t];
        const auto& b = read.mission.tasks()[t];
        EXPECT_EQ(a.id, b.id);
        EXPECT_EQ(a.type, b.type);
        EXPECT_EQ(a.deps, b.deps);
        EXPECT_EQ(a.reqno(), b.reqno());
        ASSERT_EQ(a.slots.size(), b.slots.size());
        for (std::size_t s = 0; s < a.slots.size(); ++s) {
          EXPECT_EQ(a.slots[s].capabilities, b.slots[s].capabilities);
          EXPECT_EQ(a.slots[s].count, b.slots[s].count);
        }
        EXPECT_EQ(a.relinfo.number("duration", -1), b.relinfo.number("duration", -2));
      }
      demir::sim::RunOptions ro;
      ro.deterministic_summary = true;
      demir::PluginLoader loader;
      const auto x = demir::test::run_and_check(direct, ro, loader, demir::test::test_out_dir("direct_" + name + traffic));
      const auto y = demir::test::run_and_check(read, ro, loader, demir::test::test_out_dir("read_" + name + traffic));
      ASSERT_TRUE(x.achieved) << x.reason;
      EXPECT_EQ(x.completion_time, y.completion_time);
      EXPECT_EQ(x.transport.sent, y.transport.sent);
      EXPECT_EQ(x.transport.bytes_sent, y.transport.bytes_sent);
      ASSERT_EQ(x.events.size(), y.events.size());
      for (std::size_t i = 0; i < x.events.size(); ++i)
        ASSERT_EQ(demir::sim::to_json_line(x.events[i]), demir::sim::to_json_line(y.events[i])) << "event " << i;
    }
}

TEST(PsplibRunConfig, RefusesAnUnknownTrafficAndABadTimeStep) {
  const auto inst = demir::psplib::parse_psplib_file(data_path("j301_1.sm"));
  demir::psplib::ConversionOptions opt;
  opt.traffic = "heavy";
  EXPECT_THROW(demir::psplib::run_config(inst, opt), demir::InputError);
  opt.traffic = "lean";
  opt.time_step = 0;
  EXPECT_THROW(demir::psplib::run_config(inst, opt), demir::InputError);
  opt.time_step = 1e9;
  EXPECT_THROW(demir::psplib::run_config(inst, opt), demir::InputError);
}

}  // namespace
