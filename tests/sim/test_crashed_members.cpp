// Coalitions that lose members to crashes, through the real runner (abstract world, ideal
// radio): the survivors must still achieve what they can staff (docs/allocation.md, Coalition
// repair). Both cases come from `demir campaign --runs 10000 --seed 1`, which ran them to the
// time limit, their campaign bound.
#include "sim_fixture.hpp"

using namespace demir;
using namespace demir::test;

namespace {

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

}  // namespace
