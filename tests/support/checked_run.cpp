#include "support/checked_run.hpp"

#include <gtest/gtest.h>

#include <demir/check/run_windows.hpp>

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

InvariantOptions invariant_options(const RunConfig& config, double delay) { return check::run_windows(config, delay); }

InvariantOptions invariant_options(const RunConfig& config) { return check::run_windows(config); }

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
