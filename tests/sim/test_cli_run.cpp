// `demir run` as a user calls it: exit statuses 0 (achieved), 3 (not achieved), 2 (bad input),
// and the three output files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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
}

TEST(CliRun, UnachievableMissionExitsThree) {
  const auto out = out_dir();
  EXPECT_EQ(demir_run(kWarmup + " --out " + out.string() + " --fail r2@1 --fail r4@1"), 3);
}

TEST(CliRun, BadInputExitsTwo) {
  const auto out = out_dir();
  EXPECT_EQ(demir_run("/nonexistent/config.yaml --out " + out.string()), 2);
  EXPECT_EQ(demir_run(kWarmup + " --out " + out.string() + " --fail r2"), 2);
  EXPECT_EQ(demir_run(kWarmup + " --out " + out.string() + " --fail nobody@3"), 2);
  EXPECT_EQ(demir_run(kWarmup + " --out " + out.string() + " --fail r2@-1"), 2);
}

}  // namespace
