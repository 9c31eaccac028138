// Auctions that survive the radio (issue 14, item 2): with the default agent settings, warmup
// and j30 instances are achieved under latency, jitter, loss and duplication, and every run's
// events keep the invariants (support/checked_run.hpp). A bounded grid; the full sweep is
// docs/reliability.md (demir_radio_sweep).
#include "sim_fixture.hpp"
#include "support/radio_conditions.hpp"

#include <demir/psplib/conversion.hpp>
#include <demir/psplib/instance.hpp>

#include <gtest/gtest.h>

#include <tuple>

namespace demir::test {
namespace {

const RadioConditions kGrid[] = {
    {0.05, 0.0, 0.0, 0.0},  // issue 14: 2 of 6 tasks before the windows came from the transport
    {0.5, 0.5, 0.0, 0.0},   // issue 14: 0 of 15 seeds
    {0.0, 0.0, 0.3, 0.0},   // issue 14: two coalitions of one task, starts after achievement
    {1.0, 0.5, 0.3, 0.1},   // the corner of item 2's target
};

RunConfig base(const std::string& which) {
  if (which == "warmup") return warmup();
  const auto inst = psplib::parse_psplib_file(DEMIR_SOURCE_DIR "/tests/psplib/data/" + which + ".sm");
  const auto yaml = psplib::run_config_yaml(inst);
  return parse_run_config(Params(load_yaml_string(yaml, which + ".yaml"), which + ".yaml"));
}

using GridCase = std::tuple<std::string, int, std::uint64_t>;  // config, condition, seed

class RadioGrid : public ::testing::TestWithParam<GridCase> {};

TEST_P(RadioGrid, AchievedWithDefaultAgentSettingsAndInvariantsClean) {
  const auto& [which, condition, seed] = GetParam();
  const auto& radio = kGrid[condition];
  auto cfg = on_radio(base(which), radio);
  cfg.seed = seed;
  const auto r = run_checked(cfg, {}, "radio_grid_" + which + "_" + std::to_string(condition) + "_" + std::to_string(seed));
  EXPECT_TRUE(r.achieved) << which << ", " << radio.label() << ", seed " << seed << ": " << r.reason << " ("
                          << r.tasks_achieved << " of " << r.tasks_total << ")";
  EXPECT_DOUBLE_EQ(r.delivery_delay, radio.latency + radio.jitter);  // what the agents' windows came from
}

std::string name(const ::testing::TestParamInfo<GridCase>& info) {
  return std::get<0>(info.param) + "_radio" + std::to_string(std::get<1>(info.param)) + "_seed" +
         std::to_string(std::get<2>(info.param));
}

INSTANTIATE_TEST_SUITE_P(Warmup, RadioGrid,
                         ::testing::Combine(::testing::Values("warmup"), ::testing::Range(0, 4),
                                            ::testing::Values(5273064u, 1233367319u, 7u)),
                         name);
// j301_1 (41 robots, coalitions of up to 10) under delay and at the loss corner. Over 40 seeds
// of the corner, 40 achieved with the invariants clean (docs/reliability.md, Radio sweep).
INSTANTIATE_TEST_SUITE_P(J30, RadioGrid,
                         ::testing::Combine(::testing::Values("j301_1"), ::testing::Values(1, 3),
                                            ::testing::Values(1u, 2u, 3u, 4u)),
                         name);

}  // namespace
}  // namespace demir::test
