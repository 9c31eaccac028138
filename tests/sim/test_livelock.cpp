// No livelock, no unbounded output (docs/allocation.md, "Livelock and unbounded output"), through
// the runner on the kinematic world: a `work` location a robot can never reach is failed as
// stuck, retried after a growing back-off, and becomes unachievable; a run without progress
// stalls; the event log's bound stops a run cleanly, keeping what it wrote.
#include "scripted_transport.hpp"
#include "sim_fixture.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace {

using namespace demir;
using namespace demir::test;

// One robot and one `work` task 0.01 m from the east wall: the robot stops at its radius
// (0.035 m) from the wall, farther than the arrival tolerance (0.02 m), and can never arrive.
const char* kWallMission = R"(
arena: {size: [5, 5], walls: true}
tasks:
  - {id: by_the_wall, type: work, relinfo: {duration: 1, location: [4.99, 1.0]}}
)";

RunConfig wall_config(int max_failures) {
  return config_from("wall" + std::to_string(max_failures), R"(
team:
  - {id: r1, start: {position: [4.0, 1.0], heading: 0.0}}
world: kinematic
transport: ideal
task_types: {work: {stuck_time: 1}}
max_task_failures: )" + std::to_string(max_failures) + R"(
time_limit: 600
)",
                     kWallMission);
}

TEST(Livelock, AWorkLocationTooCloseToAWallIsFailedAsStuckAndBecomesUnachievable) {
  const auto cfg = wall_config(6);
  const auto r = run_checked(cfg, {}, "wall");
  EXPECT_FALSE(r.achieved);
  EXPECT_EQ(r.reason, "unachievable: by_the_wall failed 6 times (last: stuck on the way to the work location)");
  const auto failed = of_type(r, "task_failed", "by_the_wall");
  ASSERT_EQ(failed.size(), 6u);
  // Well before the time limit: each attempt is 1 s of being stuck plus the back-off.
  EXPECT_LT(r.end_time, 120.0);
}

TEST(Livelock, ARobotBacksOffFromATaskItFailedLongerAfterEachFailure) {
  const auto r = run_checked(wall_config(6), {}, "wall_backoff");
  const auto failed = of_type(r, "task_failed", "by_the_wall");
  const auto opened = of_type(r, "auction_opened", "by_the_wall");
  ASSERT_EQ(failed.size(), 6u);
  // After its k-th failure the robot waits heartbeat_period (1 s) x 2^(k-1) before it selects
  // and announces the task again: 1, 2, 4, 8, 16 s.
  for (std::size_t k = 0; k + 1 < failed.size(); ++k) {
    const auto next = std::find_if(opened.begin(), opened.end(), [&](const auto& e) { return e.t > failed[k].t; });
    ASSERT_NE(next, opened.end()) << "no auction after failure " << k + 1;
    const double wait = next->t - failed[k].t, expected = std::ldexp(1.0, static_cast<int>(k));
    EXPECT_GE(wait, expected - 1e-9) << "failure " << k + 1;
    EXPECT_LT(wait, expected + 0.1) << "failure " << k + 1 << ": re-announced as soon as the back-off ended";
  }
}

TEST(Livelock, ARunWithoutProgressStalls) {
  // A coalition of two that can never form: every message is lost, so nobody ever hears a bid.
  auto cfg = config_from("stall", R"(
team:
  - {id: r1, capabilities: [x], start: {position: [1.0, 1.0], heading: 0.0}}
  - {id: r2, capabilities: [x], start: {position: [2.0, 1.0], heading: 0.0}}
world: kinematic
stall_timeout: 40
time_limit: 600
)",
                         R"(
tasks:
  - {id: pair, type: work, reqcap: [x], reqno: 2, relinfo: {duration: 1, location: [1.5, 2.0]}}
)");
  auto silent = std::make_shared<ScriptedTransport>();
  silent->add({.match = [](const protocol::Message&, const std::string&, double) { return true; }});
  sim::RunOptions opt;
  opt.transport = silent;
  const auto r = run_checked(cfg, opt, "stall");
  EXPECT_FALSE(r.achieved);
  EXPECT_EQ(r.reason.rfind("stalled: no progress for 40 s", 0), 0u) << r.reason;
  EXPECT_NEAR(r.end_time, 40.0, 0.06);
  EXPECT_TRUE(of_type(r, "task_started").empty());
}

TEST(Livelock, ExecutingIsProgressSoALongTaskDoesNotStall) {
  // One robot works 100 s, far longer than the stall timeout.
  auto cfg = config_from("long_work", R"(
team:
  - {id: r1, start: {position: [1.0, 1.0], heading: 0.0}}
world: kinematic
transport: ideal
stall_timeout: 20
time_limit: 600
)",
                         R"(
tasks:
  - {id: long, type: work, relinfo: {duration: 100, location: [1.0, 1.5]}}
)");
  const auto r = run_checked(cfg, {}, "long_work");
  EXPECT_TRUE(r.achieved) << r.reason;
}

TEST(Livelock, TheEventLogBoundStopsTheRunKeepingWhatItWrote) {
  auto cfg = warmup();
  cfg.max_event_log_mb = 0.002;  // 2000 bytes: a few dozen events
  const auto dir = out_dir("log_bound");
  sim::RunOptions opt;
  opt.out_dir = dir;
  opt.deterministic_summary = true;
  const auto r = sim::run(cfg, opt, sim_loader());
  EXPECT_FALSE(r.achieved);
  EXPECT_EQ(r.reason, "event log limit: events.jsonl reached max_event_log_mb = 0.002 MB");
  EXPECT_GT(r.events_dropped, 0u);
  const auto log = slurp(dir / "events.jsonl");
  // Everything up to the bound, then mission_end (which is always written).
  const auto last_line = log.rfind('\n', log.size() - 2);
  const auto end = nlohmann::json::parse(log.substr(last_line + 1));
  EXPECT_EQ(end["type"], "mission_end");
  EXPECT_EQ(end["reason"], r.reason);
  EXPECT_LE(last_line + 1, 2000u);
  EXPECT_GT(last_line + 1, 1500u) << "the log was filled up to its bound";
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["reason"], r.reason);
  EXPECT_EQ(summary["events_dropped"], r.events_dropped);
  // The events kept in memory are bounded the same way.
  EXPECT_EQ(r.events.size(), static_cast<std::size_t>(std::count(log.begin(), log.end(), '\n')));
}

TEST(Livelock, TheBoundsAreReadAndCheckedFromTheRunConfig) {
  const auto cfg = warmup();
  EXPECT_EQ(cfg.max_task_failures, 8);
  EXPECT_EQ(cfg.stall_timeout, 300.0);
  EXPECT_EQ(cfg.max_event_log_mb, 512.0);
  for (const char* bad : {"max_task_failures: 0", "stall_timeout: -1", "max_event_log_mb: 0", "max_task_failures: 1.5"}) {
    try {
      (void)config_from("bad_bound", std::string("team: [{id: r1}]\n") + bad + "\n", kWallMission);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputErrors& e) {
      EXPECT_NE(std::string(e.what()).find("bad_bound.yaml:3:"), std::string::npos) << e.what();
    }
  }
}

// Two robots that each need the other for the task each selected, over a radio with about 1 s
// of latency: each auction lasts a round trip (2.7 s), each bound its auctioneer, and the retry
// after "could not fill slots" (0.5-1.5 s) always came before the other's announce could reach
// an idle robot, or a robot that had bid opened its own auction and declined the Award. Neither
// coalition ever formed (campaign seed 1, run1459: time limit at 187.5 s with 1 of 3 tasks).
TEST(Livelock, TwoRobotsThatEachNeedTheOtherOverASlowRadioFormTheirCoalitions) {
  const auto cfg = config_from("slow_pair", R"(
team:
  - {id: r1, capabilities: [], max_speed: 0.27}
  - {id: r2, capabilities: [gripper], max_speed: 0.33}
world: kinematic
transport: {id: zmq_radio, params: {latency: 0.76, jitter: 0.49}}
seed: 1160845892
time_limit: 187.5
)",
                               R"(
mission: {name: slow_pair}
arena: {size: [3, 2.6], walls: true}
tasks:
  - {id: t1, type: work, reqno: 1, relinfo: {duration: 1.2, location: [1.19, 1.85]}}
  - id: t2
    type: work
    slots: [{capabilities: [gripper], count: 1}, {capabilities: [], count: 1}]
    relinfo: {duration: 2.1, location: [1.2, 0.76]}
  - id: t3
    type: work
    slots: [{capabilities: [], count: 1}, {capabilities: [gripper], count: 1}]
    relinfo: {duration: 3.8, location: [1.43, 1.98]}
)");
  const auto r = run_checked(cfg, {}, "slow_pair");
  EXPECT_TRUE(r.achieved) << r.reason << " (" << r.tasks_achieved << " of " << r.tasks_total << ")";
}

}  // namespace
