// Partial connectivity (issue 14, item 3; docs/allocation.md): over a radio that does not reach
// across the arena, robots relay what they hear, a robot heard again is readmitted, and a
// coalition whose members cannot hear each other meets where its task is. Every run's events
// keep the invariants (support/checked_run.hpp).
#include "sim_fixture.hpp"
#include "support/radio_conditions.hpp"

#include <gtest/gtest.h>

namespace demir::test {
namespace {

// Three robots in a row, 2 m apart, over a 2.5 m radio: r1 and r3 never hear each other
// directly. r3 works 30 s where it stands; r1 and r2 have nothing to do and stay put.
constexpr const char* kRowMission = R"(
mission: {name: row}
arena: {size: [6, 2], walls: false}
tasks:
  - {id: wait, type: work, reqcap: [slow], relinfo: {duration: 30, location: [5.0, 1.0]}}
)";

RunConfig row(int relay_hops) {
  std::string cfg = R"(
team:
  - {id: r1, capabilities: [fast], start: {position: [1.0, 1.0], heading: 0}}
  - {id: r2, capabilities: [fast], start: {position: [3.0, 1.0], heading: 0}}
  - {id: r3, capabilities: [slow], start: {position: [5.0, 1.0], heading: 0}}
world: kinematic
transport: {id: zmq_radio, params: {range: 2.5}}
time_limit: 40
)";
  if (relay_hops >= 0) cfg += "agent: {relay_hops: " + std::to_string(relay_hops) + "}\n";
  return config_from("row" + std::to_string(relay_hops), cfg, kRowMission);
}

bool presumed(const sim::RunResult& r, const std::string& who, const std::string& by) {
  for (const auto& e : of_type(r, "robot_presumed_failed"))
    if (e.by == by && has(e.robots, who)) return true;
  return false;
}

TEST(PartialConnectivity, RelayedKeepalivesKeepRobotsOutOfRangeOfEachOtherAlive) {
  const auto r = run_checked(row(-1), {}, "row_relayed");  // relaying on by default: 2.5 m < 6.3 m
  EXPECT_FALSE(presumed(r, "r3", "r1"));
  EXPECT_FALSE(presumed(r, "r1", "r3"));
  EXPECT_TRUE(r.achieved) << r.reason;
}

TEST(PartialConnectivity, WithoutRelayingRobotsOutOfRangePresumeEachOtherFailed) {
  const auto r = run_checked(row(0), {}, "row_direct");
  EXPECT_TRUE(presumed(r, "r3", "r1"));
  EXPECT_TRUE(presumed(r, "r1", "r3"));
  EXPECT_FALSE(presumed(r, "r2", "r1"));  // in range: heard directly
}

// warmup's four robots start in the arena's corners, 4 m apart; at half the 7.1 m diagonal
// nobody hears anybody, and the two grippers must meet for clear_path and assemble.
class HalfDiagonal : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(HalfDiagonal, WarmupIsAchievedByRobotsThatStartOutOfRangeOfEachOther) {
  RadioConditions radio;
  radio.range = 0.5;
  auto cfg = on_radio(warmup(), radio);
  cfg.seed = GetParam();
  const auto r = run_checked(cfg, {}, "half_warmup_" + std::to_string(GetParam()));
  EXPECT_TRUE(r.achieved) << "seed " << GetParam() << ": " << r.reason << " (" << r.tasks_achieved << " of "
                          << r.tasks_total << ")";
}

INSTANTIATE_TEST_SUITE_P(Seeds, HalfDiagonal, ::testing::Values(1u, 2u, 3u, 5273064u));

// Without relaying the grippers still meet where clear_path is (before these rules warmup
// stalled here at 2 of 6 tasks on every seed: nobody heard anybody after t = 5 s).
TEST(PartialConnectivity, WithoutRelayingRobotsStillMeetAtTheTaskTheyCannotStaffFromWhereTheyStand) {
  RadioConditions radio;
  radio.range = 0.5;
  auto cfg = on_radio(warmup(), radio);
  cfg.agent.relay_hops = 0;
  const auto r = run_checked(cfg, {}, "half_warmup_direct");
  EXPECT_TRUE(r.achieved) << r.reason;
  EXPECT_FALSE(of_type(r, "task_started", "clear_path").empty());
}

// The partner is on its way but slow: the robot waiting at the task gives up after its travel
// and 6 failure timeouts, backs off, and takes the task up again; they meet in the end.
TEST(PartialConnectivity, ARobotWaitingInVainGivesUpBacksOffAndTriesAgain) {
  const auto cfg = config_from("slow_pair", R"(
team:
  - {id: r1, capabilities: [gripper], start: {position: [0.5, 0.5], heading: 0}}
  - {id: r2, capabilities: [gripper], max_speed: 0.02, start: {position: [4.5, 4.5], heading: 0}}
world: kinematic
transport: {id: zmq_radio, params: {range: 2.0}}
time_limit: 900
)",
                               R"(
mission: {name: slow_pair}
arena: {size: [5, 5]}
tasks:
  - {id: lift, type: work, reqcap: [gripper], reqno: 2, relinfo: {duration: 5, location: [1.5, 1.5]}}
)");
  const auto r = run_checked(cfg, {}, "slow_pair");
  EXPECT_TRUE(r.achieved) << r.reason;
  bool gave_up = false;
  for (const auto& e : of_type(r, "auction_cancelled", "lift"))
    gave_up |= e.reason == "no coalition came" && e.robots == std::vector<std::string>{"r1"};
  EXPECT_TRUE(gave_up);
}

// Two robots out of range of each other have nobody to relay through (relay_hops() is 0), but
// they must still meet at the task that needs both: before, each presumed the other failed at
// t = 5 s and neither selected the task again (campaign seed 1, run6169: time limit).
TEST(PartialConnectivity, TwoRobotsOutOfRangeWithNobodyToRelayMeetAtTheirTask) {
  const auto cfg = config_from("pair_apart", R"(
team:
  - {id: r1, capabilities: [a], max_speed: 0.34, start: {position: [0.3, 0.3], heading: 0}}
  - {id: r2, capabilities: [b], max_speed: 0.3, start: {position: [3.1, 2.6], heading: 0}}
world: kinematic
transport: {id: zmq_radio, params: {range: 1.5}}
time_limit: 60
)",
                               R"(
mission: {name: pair_apart}
arena: {size: [3.4, 2.9], walls: true}
tasks:
  - {id: t1, type: work, reqno: 2, relinfo: {duration: 5, location: [1.7, 1.45]}}
)");
  const auto r = run_checked(cfg, {}, "pair_apart");
  EXPECT_TRUE(r.achieved) << r.reason;
}

// r1 does t1 in a corner and stays there; r2, the only camera, starts out of range in the other
// corner and never hears t1 achieved. It goes where t1 is done (seek.cpp), hears r1's status
// there and does t2. Before, it waited where it stood until the time limit (campaign seed 1,
// run3510, run8989, run4983, run5583, run9397, run7241).
TEST(PartialConnectivity, AnIdleRobotCutOffFromItsPredecessorGoesWhereItIsDone) {
  const auto cfg = config_from("seek_pair", R"(
team:
  - {id: r1, capabilities: [laser], max_speed: 0.3, start: {position: [0.4, 0.4], heading: 0}}
  - {id: r2, capabilities: [camera], max_speed: 0.3, start: {position: [3.6, 2.6], heading: 0}}
world: kinematic
transport: {id: zmq_radio, params: {range: 1.5}}
time_limit: 120
)",
                               R"(
mission: {name: seek_pair}
arena: {size: [4, 3], walls: true}
tasks:
  - {id: t1, type: work, reqcap: [laser], relinfo: {duration: 3, location: [0.6, 0.4]}}
  - {id: t2, type: work, reqcap: [camera], deps: [t1], relinfo: {duration: 3, location: [1.0, 0.8]}}
)");
  const auto r = run_checked(cfg, {}, "seek_pair");
  EXPECT_TRUE(r.achieved) << r.reason;
  EXPECT_TRUE(presumed(r, "r1", "r2"));  // out of range of each other at first
  const auto done = of_type(r, "task_achieved", "t2");
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].robots, std::vector<std::string>{"r2"});
}

}  // namespace
}  // namespace demir::test
