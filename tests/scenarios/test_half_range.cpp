// Partial connectivity (issue 14, item 3): every shipped config with its radio's range cut to
// half the arena's diagonal is achieved, on its own world, with the invariants clean
// (docs/allocation.md, Partial connectivity; the sweep in docs/reliability.md).
#include "support/checked_run.hpp"
#include "support/radio_conditions.hpp"

#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/sim/runner.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

namespace {

using Case = std::tuple<std::string, std::uint64_t>;  // config, seed

class HalfRange : public ::testing::TestWithParam<Case> {};

TEST_P(HalfRange, ShippedConfigIsAchievedWithTheRangeAtHalfTheArenasDiagonal) {
  const auto& [name, seed] = GetParam();
  demir::PluginLoader loader;
  auto config = demir::load_run_config(std::string(DEMIR_SOURCE_DIR) + "/configs/" + name + ".yaml");
  const auto plugins = loader.plugins();
  if (std::none_of(plugins.begin(), plugins.end(), [&](const auto& r) {
        return r.kind == demir::plugin::Kind::world_model && r.id == config.world.id;
      }))
    GTEST_SKIP() << "world '" << config.world.id << "' is not built";
  demir::test::RadioConditions radio;
  radio.range = 0.5;
  config = demir::test::on_radio(config, radio);
  config.seed = seed;
  demir::sim::RunOptions options;
  options.deterministic_summary = true;
  for (const auto& f : config.failures) options.failures.push_back({f.robot, f.at});
  const auto r = demir::test::run_and_check(config, options, loader,
                                            demir::test::test_out_dir(name + "_" + std::to_string(seed)));
  EXPECT_TRUE(r.achieved) << name << ", seed " << seed << ": " << r.reason << " (" << r.tasks_achieved << " of "
                          << r.tasks_total << ")";
}

std::string label(const ::testing::TestParamInfo<Case>& info) {
  return std::get<0>(info.param) + "_seed" + std::to_string(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(Configs, HalfRange,
                         ::testing::Combine(::testing::Values("paper_fig1", "paper_fig2", "paper_fig3", "warmup",
                                                              "warmup_failure"),
                                            ::testing::Values(1u, 2u)),
                         label);

}  // namespace
