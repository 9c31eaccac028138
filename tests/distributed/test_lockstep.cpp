// `demir launch` (a world and one agent process per robot, over real tcp) gives byte-identical
// summary.json, events.jsonl and trajectories.csv to `demir run` with the same config and seed.
#include "dist_fixture.hpp"

#include <gtest/gtest.h>

namespace {

using namespace demir::test;

void expect_same_as_run(const std::string& config, const std::string& name) {
  const auto a = fresh(name + "_run"), b = fresh(name + "_launch");
  ASSERT_EQ(demir_cli("run " + config + " --seed 3 --deterministic-summary --quiet --out " + a.string() + " 2>/dev/null"), 0);
  ASSERT_EQ(demir_cli("launch " + config + " --seed 3 --deterministic-summary --quiet --out " + b.string() + " 2>" +
                  (fs::path(DEMIR_DIST_WORK_DIR) / (name + "_launch.log")).string()),
            0)
      << slurp(fs::path(DEMIR_DIST_WORK_DIR) / (name + "_launch.log"));
  for (const char* f : {"summary.json", "events.jsonl", "trajectories.csv"}) {
    ASSERT_TRUE(fs::exists(b / f)) << f;
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f << " of demir launch differs from demir run's";
  }
  const auto d = json_of(b / "distributed.json");
  EXPECT_TRUE(d["dead_agents"].empty()) << d.dump();
  EXPECT_EQ(d["malformed_frames"], 0);
}

TEST(Lockstep, LaunchGivesTheSameFilesAsRunOnWarmup) { expect_same_as_run(kWarmup, "warmup"); }

TEST(Lockstep, LaunchGivesTheSameFilesAsRunOnPaperFig2) {
  expect_same_as_run(DEMIR_SOURCE_DIR "/configs/paper_fig2.yaml", "fig2");
}

// The config's failures: happen in the world process (r2 stops at 60 s): the others presume
// it failed through their heartbeats, exactly as in one process.
TEST(Lockstep, LaunchGivesTheSameFilesAsRunWithAConfiguredFailure) {
  expect_same_as_run(DEMIR_SOURCE_DIR "/configs/warmup_failure.yaml", "warmup_failure");
}

}  // namespace
