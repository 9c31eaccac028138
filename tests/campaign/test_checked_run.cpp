// A campaign run end to end: files written, run as `demir run` runs them, checked by the
// invariant checker and the oracle; and what the report makes of a few runs.
#include <demir/campaign/checked_run.hpp>
#include <demir/campaign/generator.hpp>
#include <demir/campaign/report.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using demir::campaign::RunSpec;

fs::path scratch(const std::string& name) { return fs::path(::testing::TempDir()) / "demir_campaign_runs" / name; }

// Abstract world, ideal radio: r1 has the only camera; `look` needs it, then `report` anyone.
RunSpec small_spec() {
  RunSpec s;
  s.id = "hand";
  s.world = "abstract";
  s.robots = {{"r1", {"camera"}, 1e9, 0.3}, {"r2", {}, 1e9, 0.3}};
  s.tasks = {{"look", {{{"camera"}, 1}}, {}, 3.0, 1, 1, 0}, {"report", {{{}, 1}}, {"look"}, 2.0, 1, 1, 0}};
  s.time_limit = 100;
  return s;
}

TEST(CheckedRun, AnAchievedRunIsClean) {
  demir::PluginLoader loader;
  const auto o = demir::campaign::checked_run(small_spec(), scratch("achieved"), loader);
  EXPECT_TRUE(o.ok()) << o.violations.front();
  EXPECT_TRUE(o.achieved) << o.reason;
  EXPECT_TRUE(o.oracle.achievable);
  EXPECT_EQ(o.tasks_achieved, 2u);
  EXPECT_NEAR(o.completion_time, 5.0, 0.5);
  EXPECT_TRUE(fs::exists(scratch("achieved") / "events.jsonl"));
}

// Box2D's default wheels reach 0.075 m/s and refuse faster robots: the campaign's box2d runs
// are written with wheels fast enough for the 0.3 m/s drawn, so they run rather than fail.
TEST(CheckedRun, ABox2dRunGetsWheelsAsFastAsItsRobots) {
  auto s = small_spec();
  s.world = "box2d";
  demir::PluginLoader loader;
  const auto o = demir::campaign::checked_run(s, scratch("box2d"), loader);
  for (const auto& v : o.violations) EXPECT_NE(v.rfind("error:", 0), 0u) << v;
  EXPECT_TRUE(o.achieved) << o.reason;
}

TEST(CheckedRun, AFailureThatLeavesATaskUnstaffableIsCleanWhenTheRunSaysSo) {
  auto s = small_spec();
  s.failures = {{"r1", 1.0}};  // before `look` (3 s of work) is done
  demir::PluginLoader loader;
  const auto o = demir::campaign::checked_run(s, scratch("unachievable"), loader);
  EXPECT_FALSE(o.oracle.achievable);
  EXPECT_EQ(o.oracle.unstaffable, std::vector<std::string>{"look"});  // `report` only needs a robot
  EXPECT_FALSE(o.achieved);
  EXPECT_EQ(o.reason.rfind("unachievable", 0), 0u) << o.reason;
  EXPECT_TRUE(o.ok()) << o.violations.front();
}

TEST(CheckedRun, AFailureAfterTheTaskItWasNeededForChangesNothing) {
  auto s = small_spec();
  s.failures = {{"r1", 4.0}};  // `look` is done at 3 s; r2 can write the report
  demir::PluginLoader loader;
  const auto o = demir::campaign::checked_run(s, scratch("late_failure"), loader);
  EXPECT_TRUE(o.oracle.achievable);
  EXPECT_TRUE(o.achieved) << o.reason;
  EXPECT_TRUE(o.ok()) << o.violations.front();
}

TEST(CheckedRun, ARunThatMissesItsBoundIsATimeLimitViolation) {
  auto s = small_spec();
  s.time_limit = 2.0;  // the mission needs 5 s of work
  demir::PluginLoader loader;
  const auto dir = scratch("missed");
  const auto o = demir::campaign::checked_run(s, dir, loader);
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(demir::campaign::violation_name(o.violations.front()), "time_limit") << o.violations.front();
  EXPECT_TRUE(fs::exists(dir / "config.yaml"));
  EXPECT_TRUE(fs::exists(dir / "mission.yaml"));
}

TEST(CheckedRun, AConfigTheLoaderRefusesIsAnError) {
  auto s = small_spec();
  s.tasks[0].deps = {"nowhere"};
  demir::PluginLoader loader;
  const auto o = demir::campaign::checked_run(s, scratch("refused"), loader);
  ASSERT_EQ(o.violations.size(), 1u);
  EXPECT_EQ(demir::campaign::violation_name(o.violations[0]), "error");
  EXPECT_NE(o.violations[0].find("nowhere"), std::string::npos) << o.violations[0];
}

TEST(CampaignReport, OneCsvRowPerRunAndTotalsByCondition) {
  demir::campaign::Campaign c;
  c.seed = 4;
  auto a = small_spec(), b = small_spec();
  b.id = "other";
  b.failures = {{"r1", 1.0}};
  c.specs = {a, b};
  demir::campaign::RunOutcome ok, bad;
  ok.achieved = true;
  ok.reason = "achieved";
  bad.reason = "time limit";
  bad.violations = {"time_limit: the mission was still achievable, \"really\""};
  c.outcomes = {ok, bad};
  const auto file = scratch("report.csv");
  fs::create_directories(file.parent_path());
  demir::campaign::write_csv(c, file);
  std::ifstream in(file);
  std::string header, row1, row2, extra;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header.rfind("run,condition,world,radio,", 0), 0u);
  EXPECT_EQ(row1.rfind("hand,abstract/ideal/none,abstract,ideal,", 0), 0u) << row1;
  EXPECT_NE(row2.find(",r1@1,"), std::string::npos) << row2;
  EXPECT_NE(row2.find(",violation,\"time_limit: the mission was still achievable, \"\"really\"\"\""), std::string::npos)
      << row2;

  const auto j = demir::campaign::summary(c);
  EXPECT_EQ(j["runs"], 2);
  EXPECT_EQ(j["achieved"], 1);
  EXPECT_EQ(j["runs_with_violations"], 1);
  EXPECT_EQ(j["violations"]["time_limit"], 1);
  EXPECT_EQ(j["failing_runs"][0], "other");
  ASSERT_EQ(j["conditions"].size(), 2u);
  EXPECT_EQ(j["conditions"][0]["condition"], "abstract/ideal/fail");
  const auto t = demir::campaign::table(c);
  EXPECT_NE(t.find("abstract/ideal/none"), std::string::npos) << t;
  EXPECT_NE(t.find("time_limit"), std::string::npos) << t;
}

}  // namespace
