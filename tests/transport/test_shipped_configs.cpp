// The shipped configs (configs/*.yaml, examples/*/config.yaml) run on the ZeroMQ radio over
// inproc (issue 7), with a range that covers their arena, no loss and no latency; and with those
// settings the radio changes nothing: each run gives the events and message counts of `ideal`.
#include "support/checked_run.hpp"

#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/sim/runner.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> shipped_configs() {
  std::vector<std::string> out;
  const fs::path src(DEMIR_SOURCE_DIR);
  for (const auto& e : fs::directory_iterator(src / "configs"))
    if (e.path().extension() == ".yaml") out.push_back(fs::relative(e.path(), src).string());
  for (const auto& e : fs::directory_iterator(src / "examples"))
    if (fs::exists(e.path() / "config.yaml")) out.push_back(fs::relative(e.path() / "config.yaml", src).string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string describe(const demir::agent::Event& e) {
  std::ostringstream s;
  s.precision(17);
  s << e.t << ' ' << e.type << ' ' << e.task << " [";
  for (const auto& r : e.robots) s << r << ' ';
  s << "] " << e.cost.value_or(-1) << ' ' << e.reqno.value_or(-1) << ' ' << e.previous.value_or(-1) << ' '
    << e.auctioneer << ' ' << e.reason << ' ' << e.for_task << ' ' << e.by << ' ' << e.achieved.value_or(false);
  return s.str();
}

demir::sim::RunResult run(const demir::RunConfig& config) {
  demir::PluginLoader loader;
  demir::sim::RunOptions options;
  options.deterministic_summary = true;
  static int runs = 0;
  return demir::test::run_and_check(config, options, loader, demir::test::test_out_dir(std::to_string(runs++)));
}

struct ShippedConfig : ::testing::TestWithParam<std::string> {
  demir::RunConfig load() const { return demir::load_run_config(std::string(DEMIR_SOURCE_DIR) + "/" + GetParam()); }
};

TEST(ShippedConfigs, AreFound) {
  const auto files = shipped_configs();
  EXPECT_NE(std::find(files.begin(), files.end(), "configs/warmup.yaml"), files.end());
  EXPECT_NE(std::find(files.begin(), files.end(), "examples/warehouse/config.yaml"), files.end());
}

TEST_P(ShippedConfig, RunsOnTheRadioWithARangeCoveringTheArena) {
  const auto config = load();
  ASSERT_EQ(config.transport.id, "zmq_radio") << GetParam() << ": issue 7 makes the radio the default transport";
  const auto& p = config.transport.params;
  const demir::Vec2 arena = config.mission.scenario.arena;
  EXPECT_GE(p.number("range", 0.0, "m"), arena.norm()) << "a robot in one corner must hear one in the other";
  EXPECT_EQ(p.number("loss", 0.0), 0.0);
  EXPECT_EQ(p.number("latency", 0.0, "s"), 0.0);
  EXPECT_FALSE(p.has("endpoint")) << "a private inproc endpoint, so two runs at once never share a hub";
}

TEST_P(ShippedConfig, GivesTheRunOfTheIdealTransport) {
  auto config = load();
  const auto radio = run(config);
  config.transport = demir::PluginChoice{"ideal", {}, {}};
  const auto ideal = run(config);
  EXPECT_EQ(radio.achieved, ideal.achieved);
  EXPECT_EQ(radio.reason, ideal.reason);
  EXPECT_EQ(radio.transport.sent, ideal.transport.sent);
  EXPECT_GT(radio.transport.sent, 0u) << "nothing was said, so nothing was compared";
  EXPECT_EQ(radio.transport.delivered, ideal.transport.delivered);
  EXPECT_EQ(radio.transport.dropped, ideal.transport.dropped);
  EXPECT_EQ(radio.transport.malformed, 0u);
  ASSERT_EQ(radio.events.size(), ideal.events.size());
  for (std::size_t i = 0; i < radio.events.size(); ++i)
    ASSERT_EQ(describe(radio.events[i]), describe(ideal.events[i])) << "event " << i << " of " << GetParam();
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(All, ShippedConfig, ::testing::ValuesIn(shipped_configs()), test_name);

}  // namespace
