// Whole runs (runner, agents, codec, real plugins): the robot executing a `work` task fails
// mid-task; the robot that takes it over resumes from the state the failed one last put in its
// Status (event task_resumed) and achieves the task sooner than starting afresh would allow.
#include "sim/sim_fixture.hpp"

#include <cmath>
#include <cstdio>

using namespace demir;
using namespace demir::test;

namespace {

constexpr double kDuration = 10.0;  // s of work the task needs

RunConfig solo(const std::string& world, const std::string& team) {
  return config_from("resume_" + world, team + "world: " + world + R"(
agent: {heartbeat_period: 0.5, failure_timeout: 1.5}
time_step: 0.05
time_limit: 120
)",
                     R"(
mission: {name: resume}
arena: {size: [4, 4]}
tasks:
  - {id: job, type: work, reqno: 1, relinfo: {duration: 10, location: [2.0, 2.0]}}
)");
}

struct Takeover {
  std::string executor;  // who started the task first
  double started{0.0};
  double failed_at{0.0};
  sim::RunResult run;
};

// Runs the config once to see who executes `job` and when, then again with that robot failing
// `after` s into its work.
Takeover fail_executor(const RunConfig& cfg, const std::string& name, double after) {
  Takeover k;
  const auto baseline = run_checked(cfg, {}, name + "_baseline");
  EXPECT_TRUE(baseline.achieved) << baseline.reason;
  const auto started = of_type(baseline, "task_started", "job");
  if (started.empty()) {
    ADD_FAILURE() << "nobody started the task";
    return k;
  }
  k.executor = started.front().robots.at(0);
  k.started = started.front().t;
  k.failed_at = k.started + after;
  sim::RunOptions opt;
  opt.failures = {{k.executor, k.failed_at}};
  k.run = run_checked(cfg, opt, name);
  return k;
}

TEST(ResumeEndToEnd, TheRobotTakingOverResumesTheWorkDoneSoFar) {
  const auto cfg = solo("abstract", R"(team:
  - {id: r1}
  - {id: r2}
)");
  const auto k = fail_executor(cfg, "resume_abstract", 6.0);
  ASSERT_FALSE(k.executor.empty());
  EXPECT_TRUE(k.run.achieved) << k.run.reason;
  const auto resumed = of_type(k.run, "task_resumed", "job");
  ASSERT_EQ(resumed.size(), 1u) << "the robot taking over started afresh";
  const std::string taker = resumed[0].robots.at(0);
  EXPECT_NE(taker, k.executor);
  EXPECT_EQ(resumed[0].by, k.executor) << "it resumed from a state the failed robot did not save";
  EXPECT_GT(resumed[0].t, k.failed_at);
  const auto achieved = of_type(k.run, "task_achieved", "job");
  ASSERT_EQ(achieved.size(), 1u);
  EXPECT_EQ(achieved[0].robots, std::vector<std::string>{taker});
  // Afresh, it could not finish before failure + the whole duration (it learns of the failure
  // only after the timeout, too). Resumed, only what the last status had not recorded is redone.
  EXPECT_LT(achieved[0].t, k.failed_at + kDuration);
  const auto restarted = of_type(k.run, "task_started", "job");
  ASSERT_EQ(restarted.size(), 2u);
  const double redone = achieved[0].t - restarted.back().t;
  EXPECT_LT(redone, kDuration - 6.0 + cfg.agent.failure_timeout / 3.0 + 0.2)
      << "more work redone than the last status (a keepalive every failure_timeout/3) had missed";
}

TEST(ResumeEndToEnd, InSpaceTheTakerFirstDrivesToTheWorkLocation) {
  // r1 starts at the location, r2 a little away: r1 works, fails; r2 resumes, but the saved
  // in_place was r1's, so r2 must still drive there before working.
  const auto cfg = solo("kinematic", R"(team:
  - {id: r1, start: {position: [2.0, 2.0], heading: 0.0}}
  - {id: r2, start: {position: [2.2, 2.0], heading: 3.14159}}
)");
  const auto k = fail_executor(cfg, "resume_kinematic", 6.0);
  ASSERT_EQ(k.executor, "r1");
  EXPECT_TRUE(k.run.achieved) << k.run.reason;
  const auto resumed = of_type(k.run, "task_resumed", "job");
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed[0].robots, std::vector<std::string>{"r2"});
  const auto achieved = of_type(k.run, "task_achieved", "job");
  ASSERT_EQ(achieved.size(), 1u);
  EXPECT_LT(achieved[0].t, k.failed_at + kDuration);
  // r2 stood at the location while it worked: its last trajectory row is there.
  std::istringstream rows(slurp(std::filesystem::path(DEMIR_SIM_WORK_DIR) / "resume_kinematic" / "trajectories.csv"));
  std::string line, last;
  while (std::getline(rows, line))
    if (line.find(",r2,") != std::string::npos) last = line;
  ASSERT_FALSE(last.empty());
  double t = 0, x = 0, y = 0;
  ASSERT_EQ(std::sscanf(last.c_str(), "%lf,r2,%lf,%lf", &t, &x, &y), 3) << last;
  EXPECT_LT(std::hypot(x - 2.0, y - 2.0), 0.05) << last;
}

}  // namespace
