// A coalition whose leader fails: every member goes on with the same new leader (the lowest id
// left), also when another member presumed the leader failed first and re-recruited without it.
#include "negotiator_fixture.hpp"

#include <gtest/gtest.h>

namespace demir::test {
namespace {

// Campaign seed 9, run1972: r4 presumed the leader r1 failed before r5 did and re-recruited
// keeping {r4, r5}; its Cancel ("could not fill") made r5 take {r4, r5} as its coalition with r1
// still its leader, so r5 never presumed r1 failed for this task, declined every award of r4
// ("already committed") and waited on r1 until the time limit.
TEST(Takeover, AFailedReRecruitOfAMemberThatTookOverFirstLeavesOurLeaderInOurCoalition) {
  Fixture f;  // r3, instant delivery
  auto out = f.deliver({f.msg("r1", Award{"b", 10, {"r1", "r2", "r3"}, 7.0, 3})}, 0.1);
  ASSERT_EQ(replies(out).size(), 1u);
  ASSERT_TRUE(replies(out)[0].accept);
  // r2 presumed r1 failed first: it re-recruits b keeping {r2, r3}, finds nobody and cancels.
  f.deliver({f.msg("r2", Announce{"b", 20, 3, 7.0, {"r2", "r3"}, 0.0})}, 0.2);
  f.deliver({f.msg("r2", Cancel{"b", 20, "could not fill slots"})}, 0.2);
  // r3 presumes r1 failed in its turn (r2 and r4 keep talking): r2 leads it now.
  bool presumed = false;
  for (double t = 1; t <= 7; t += 1) {
    f.deliver({f.msg("r2", Status{}), f.msg("r4", Status{})}, t);
    agent::Outbox o;
    f.agent->step(t, 0.1, RobotState{}, o);
    for (const auto& e : o.events) presumed = presumed || (e.type == "robot_presumed_failed" && e.robots[0] == "r1");
  }
  ASSERT_TRUE(presumed);
  // r2's next re-recruit, filled with r4, is its leader's award: accepted.
  out = f.deliver({f.msg("r2", Award{"b", 30, {"r2", "r3", "r4"}, 7.0, 3})}, 7.1);
  const auto r = replies(out);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].accept) << r[0].reason;
  // And its Ready goes to r2, not to the failed r1.
  agent::Outbox o;
  f.agent->step(8.0, 0.1, RobotState{}, o);
  for (const auto& [to, ready] : sent<Ready>(o)) EXPECT_EQ(to, "r2");
}

}  // namespace
}  // namespace demir::test
