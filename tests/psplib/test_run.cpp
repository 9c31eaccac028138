// A converted PSPLIB instance run end to end (runner, agents, abstract world, work tasks) with
// both selection policies: achieved, no schedule shorter than the proven optimum, no broken
// invariant, and the same events for the same seed.
#include "data_files.hpp"
#include "support/invariants.hpp"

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
  opt.out_dir = out;
  opt.deterministic_summary = true;
  demir::PluginLoader loader;
  return demir::sim::run(cfg, opt, loader);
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
  const auto violations = demir::test::check_invariants((out / "events.jsonl").string(), cfg.mission, cfg.team);
  EXPECT_TRUE(violations.empty()) << demir::test::format_violations(violations);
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

}  // namespace
