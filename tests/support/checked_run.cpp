#include "support/checked_run.hpp"

#include <gtest/gtest.h>

#include <demir/comms/radio_params.hpp>

#include <algorithm>
#include <cctype>

namespace demir::test {

std::filesystem::path test_out_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "no_test";
  name += "_" + tag;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-') c = '_';
  return std::filesystem::path(::testing::TempDir()) / "demir_runs" / name;
}

InvariantOptions invariant_options(const RunConfig& config, double delay) {
  InvariantOptions o;
  o.detection_window = config.agent.failure_timeout + config.agent.heartbeat_period + delay + 2 * config.time_step;
  o.credit_grace = delay;
  // Over a radio that loses, duplicates or delays, two coalitions of one task (a partition, a
  // lost announce) last until a status reveals them: as long as noticing a failure takes.
  comms::RadioParams radio;
  try {
    radio = comms::RadioParams::read(config.transport.params);
  } catch (const std::exception&) {
    // Not the radio's knobs (a transport of its own): judged by its delay alone.
  }
  if (delay > 0 || radio.loss > 0 || radio.loss_at_range > 0 || radio.duplicate > 0) {
    o.duplicate_window = std::max(o.duplicate_window, o.detection_window);
  }
  return o;
}

InvariantOptions invariant_options(const RunConfig& config) {
  double delay = 0;
  try {
    delay = comms::RadioParams::read(config.transport.params).worst_delay();
  } catch (const std::exception&) {
    // Not the radio's knobs: taken as instant.
  }
  return invariant_options(config, delay);
}

std::vector<Violation> expect_invariants(const std::filesystem::path& events, const RunConfig& config,
                                         const InvariantOptions& options) {
  auto v = check_invariants(events.string(), config.mission, config.team, options);
  EXPECT_TRUE(v.empty()) << format_violations(v, events.string());
  return v;
}

sim::RunResult run_and_check(const RunConfig& config, sim::RunOptions options, PluginLoader& loader,
                             const std::filesystem::path& out, std::optional<double> duplicate_window) {
  std::filesystem::remove_all(out);
  options.out_dir = out;
  auto r = sim::run(config, options, loader);
  auto io = invariant_options(config, r.delivery_delay);
  if (duplicate_window) io.duplicate_window = *duplicate_window;
  expect_invariants(out / "events.jsonl", config, io);
  return r;
}

}  // namespace demir::test
