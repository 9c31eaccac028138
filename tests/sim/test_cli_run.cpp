// `demir run` as a user calls it: exit statuses 0 (achieved), 3 (not achieved), 2 (bad input),
// and the three output files.
#include "support/checked_run.hpp"

#include <demir/config/run_config.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

int demir_run(const std::string& args) {
  const std::string cmd = std::string(DEMIR_CLI) + " run " + args + " --quiet > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kWarmup = DEMIR_SOURCE_DIR "/configs/warmup.yaml";
// One folder per test: CTest runs these tests in parallel, and one test's run overwrote the
// summary another was reading.
std::filesystem::path out_dir() {
  return std::filesystem::path(DEMIR_SIM_WORK_DIR) / "cli" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

TEST(CliRun, AchievedMissionExitsZeroAndWritesTheOutputs) {
  const auto out = out_dir();
  std::filesystem::remove_all(out);
  EXPECT_EQ(demir_run(kWarmup + " --seed 3 --out " + out.string()), 0);
  for (const char* f : {"events.jsonl", "summary.json", "trajectories.csv"})
    EXPECT_GT(std::filesystem::file_size(out / f), 0u) << f;
  std::ifstream summary(out / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"seed\": 3"), std::string::npos) << "--seed did not override the config's seed";
  const auto cfg = demir::load_run_config(kWarmup);
  demir::test::expect_invariants(out / "events.jsonl", cfg, demir::test::invariant_options(cfg));
}

TEST(CliRun, UnachievableMissionExitsThree) {
  const auto out = out_dir();
  EXPECT_EQ(demir_run(kWarmup + " --out " + out.string() + " --fail r2@1 --fail r4@1"), 3);
  const auto cfg = demir::load_run_config(kWarmup);
  demir::test::expect_invariants(out / "events.jsonl", cfg, demir::test::invariant_options(cfg));
}

// An auction window shorter than the radio's round trip closes before any bid can come back:
// validate and run refuse it alike, at the field (docs/allocation.md, Timing).
TEST(CliRun, AuctionDeadlineShorterThanTheRadiosRoundTripIsRefused) {
  const auto dir = out_dir();
  std::filesystem::create_directories(dir);
  std::ifstream in(kWarmup);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find("    latency: 0.0");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, yaml.find('\n', at) - at, "    latency: 0.4\n    jitter: 0.1");
  yaml.replace(yaml.find("mission: ../missions/"), 21, "mission: " DEMIR_SOURCE_DIR "/missions/");
  yaml.replace(yaml.find("  heartbeat_period:"), 0, "  auction_deadline: 0.8\n");
  std::ofstream(dir / "short.yaml") << yaml;
  auto said = [&](const std::string& command) {
    const auto log = dir / (command + ".log");
    const std::string flags = command == "run" ? " --quiet --out " + (dir / "out").string() : "";
    const int status = std::system((std::string(DEMIR_CLI) + " " + command + " " + (dir / "short.yaml").string() + flags +
                                    " > " + log.string() + " 2>&1").c_str());
    std::ifstream f(log);
    std::stringstream s;
    s << f.rdbuf();
    return std::pair{WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
  };
  const auto [validate_exit, validate_said] = said("validate");
  const auto [run_exit, run_said] = said("run");
  EXPECT_EQ(validate_exit, 2) << validate_said;
  EXPECT_EQ(run_exit, 2) << run_said;
  const std::string where = (dir / "short.yaml").string() + ":";
  for (const auto& s : {validate_said, run_said}) {
    EXPECT_NE(s.find("'auction_deadline' 0.8 s is shorter than an announce and its bids take"), std::string::npos) << s;
    EXPECT_NE(s.find(where), std::string::npos) << s;
  }
}

TEST(CliRun, BadInputExitsTwo) {
  const auto out = out_dir();
  EXPECT_EQ(demir_run("/nonexistent/config.yaml --out " + out.string()), 2);
  EXPECT_EQ(demir_run(kWarmup + " --out " + out.string() + " --fail r2"), 2);
  EXPECT_EQ(demir_run(kWarmup + " --out " + out.string() + " --fail nobody@3"), 2);
  EXPECT_EQ(demir_run(kWarmup + " --out " + out.string() + " --fail r2@-1"), 2);
}

}  // namespace
