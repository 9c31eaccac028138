// Coalitions that lose members to crashes, through the real runner (abstract world): the survivors must still achieve what they can staff (docs/allocation.md, Coalition
// repair). Both cases come from `demir campaign --runs 10000 --seed 1`, which ran them to the
// time limit, their campaign bound.
#include "sim_fixture.hpp"

using namespace demir;
using namespace demir::test;

namespace {

// Run1468: r1 dies in t3's coalition {r1, r2}, leaving r2 alone there; r3 then awards r2 t2
// (t2 needs both survivors). r2 queued t2 behind t3, which waited for r3: neither ever started.
// A leader alone in a coalition that needs more now leaves its task for the award.
TEST(CrashedMembers, ALeaderLeftAloneLeavesItsTaskForAnAwardThatNeedsIt) {
  const auto cfg = config_from("lone_leader", R"(
team:
  - {id: r1, capabilities: [gripper], capacity: 9.1, max_speed: 0.23}
  - {id: r2, capabilities: [gripper], max_speed: 0.18}
  - {id: r3, capabilities: [camera, gripper], max_speed: 0.3}
world: abstract
transport: ideal
seed: 306050357
time_step: 0.1
time_limit: 97.4
)",
                               R"(
mission: {name: lone_leader}
arena: {size: [3.8, 2.6], walls: true}
tasks:
  - {id: t1, type: work, reqno: 2, relinfo: {duration: 7.5, location: [0.79, 1.44]}}
  - id: t2
    type: work
    slots:
      - {capabilities: [gripper], count: 1}
      - {capabilities: [camera], count: 1}
    relinfo: {duration: 7.5, location: [1.56, 1.02]}
  - {id: t3, type: work, reqno: 2, deps: [t1], relinfo: {duration: 3.6, location: [2.07, 1.23]}}
)");
  sim::RunOptions opt;
  opt.failures = {{"r1", 10.1}};
  const auto r = run_checked(cfg, opt, "lone_leader");
  ASSERT_TRUE(r.achieved) << r.reason;
  // The path taken: r2 held t3 alone and left it for t2.
  const auto left = of_type(r, "yielded", "t3");
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].robots, std::vector<std::string>{"r2"});
  EXPECT_EQ(left[0].for_task, "t2");
  for (const std::string t : {"t2", "t3"}) {
    const auto done = of_type(r, "task_achieved", t);
    ASSERT_EQ(done.size(), 1u) << t;
    EXPECT_EQ(done[0].robots, (std::vector<std::string>{"r2", "r3"})) << t;
  }
}

// Run9882: t1's coalition {r1, r2, r3} loses r3 and r2; r1 presumes both failed in one check.
// Its re-recruit for the first still kept the second, so the coalition formed again with a dead
// member, {r1, r3, r4}, and waited for it for good.
TEST(CrashedMembers, MembersLostTogetherAreAllLeftOutOfTheReRecruit) {
  const auto cfg = config_from("lost_together", R"(
team:
  - {id: r1, capabilities: [gripper, laser], capacity: 27, max_speed: 0.28}
  - {id: r2, capabilities: [camera, gripper], capacity: 28.4, max_speed: 0.44}
  - {id: r3, capabilities: [gripper], max_speed: 0.49}
  - {id: r4, capabilities: [camera, laser], max_speed: 0.5}
  - {id: r5, capabilities: [camera], capacity: 7.6, max_speed: 0.17}
world: abstract
transport: ideal
seed: 1800386022
time_step: 0.1
time_limit: 39.4
)",
                               R"(
mission: {name: lost_together}
arena: {size: [4.5, 2.7], walls: true}
tasks:
  - {id: t1, type: work, reqno: 3, relinfo: {duration: 5.2, location: [3.16, 0.97]}}
)");
  sim::RunOptions opt;
  opt.failures = {{"r3", 3.4}, {"r2", 4.5}};
  const auto r = run_checked(cfg, opt, "lost_together");
  ASSERT_TRUE(r.achieved) << r.reason;
  const auto awards = of_type(r, "awarded", "t1");
  ASSERT_GE(awards.size(), 2u);
  EXPECT_EQ(awards.back().robots, (std::vector<std::string>{"r1", "r4", "r5"}));
  const auto done = of_type(r, "task_achieved", "t1");
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].robots, (std::vector<std::string>{"r1", "r4", "r5"}));
}

// Run7124, over a radio that delays (1 s + 0.22 s jitter, auctions open for seconds): r1 and r2
// die; r3 is left alone in t1's coalition (t1 needs r3, r4 and r5), and t3 needs all three too.
// r3 re-recruited t1 every heartbeat and so was bound to its own auction whenever r4's or r5's
// announce of t3 came: neither task was staffed before the time limit. The retry that spans the
// auction window and no own auction while a bid is out (Livelock) settle it.
TEST(CrashedMembers, ALeaderLeftAloneAndAnAuctionThatNeedsItBothGetStaffedOverASlowRadio) {
  const auto cfg = config_from("alone_gives_way", R"(
team:
  - {id: r1, capabilities: [gripper], capacity: 28.4, max_speed: 0.34}
  - {id: r2, capabilities: [gripper, laser], capacity: 9.1, max_speed: 0.41}
  - {id: r3, capabilities: [camera, gripper, laser], max_speed: 0.35}
  - {id: r4, capabilities: [], max_speed: 0.4}
  - {id: r5, capabilities: [laser], max_speed: 0.24}
world: abstract
transport:
  id: zmq_radio
  params: {range: 0, loss: 0, latency: 1, jitter: 0.22, duplicate: 0}
seed: 1092807086
time_step: 0.1
time_limit: 158.4
)",
                               R"(
mission: {name: alone_gives_way}
arena: {size: [3.5, 2.2], walls: true}
tasks:
  - {id: t1, type: work, reqno: 3, relinfo: {duration: 5.4, location: [1.82, 0.47]}}
  - {id: t2, type: work, reqno: 1, relinfo: {duration: 7.7, location: [3.01, 1.72]}}
  - id: t3
    type: work
    slots:
      - {capabilities: [], count: 1}
      - {capabilities: [], count: 2}
    deps: [t2]
    relinfo: {duration: 4.6, location: [1.82, 1.73]}
  - {id: t4, type: work, reqno: 3, deps: [t2, t3], reqcs: 9.3, relinfo: {duration: 2, location: [2.72, 0.98]}}
)");
  sim::RunOptions opt;
  opt.failures = {{"r2", 1.3}, {"r1", 5.2}};
  const auto r = run_checked(cfg, opt, "alone_gives_way");
  ASSERT_TRUE(r.achieved) << r.reason;
  for (const std::string t : {"t1", "t3", "t4"}) {
    const auto done = of_type(r, "task_achieved", t);
    ASSERT_EQ(done.size(), 1u) << t;
    EXPECT_EQ(done[0].robots, (std::vector<std::string>{"r3", "r4", "r5"})) << t;
  }
}

}  // namespace
