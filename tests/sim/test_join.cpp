// Algorithm 3's `join` decision through the real runner: a coalition that lost a member and
// could not re-recruit (everyone else was bound in another coalition) is joined by a robot as
// soon as that robot is free, not at the leader's next periodic retry.
#include "sim_fixture.hpp"

using namespace demir;
using namespace demir::test;

namespace {

// r1 and r2 execute `haul` (reqno 2); r3 and r4, the only robots that can `weld`, execute it
// (reqno 2). r2 dies at t = 5. r1 presumes it failed and re-recruits, but r3 and r4 are in a
// coalition and do not bid; r1 retries every heartbeat (3 s). When `weld` ends, r3 and r4 are
// free and their policy answers `join haul`.
RunConfig join_config() {
  return config_from("join", R"(
team:
  - {id: r1, capabilities: [lift]}
  - {id: r2, capabilities: [lift]}
  - {id: r3, capabilities: [lift, torch]}
  - {id: r4, capabilities: [lift, torch]}
world: abstract
agent: {heartbeat_period: 3.0, failure_timeout: 8.0}
time_step: 0.1
time_limit: 300
)",
                     R"(
mission: {name: join}
tasks:
  - {id: haul, type: work, reqcap: [lift], reqno: 2, relinfo: {duration: 60}}
  - {id: weld, type: work, reqcap: [torch], reqno: 2, relinfo: {duration: 31.05}}
)");
}

TEST(Join, FreedRobotJoinsTheUnderstaffedCoalitionAtOnce) {
  sim::RunOptions opt;
  opt.failures = {{"r2", 5.0}};
  const auto r = run_checked(join_config(), opt, "join_understaffed");
  ASSERT_TRUE(r.achieved) << r.reason;

  // The scenario: haul's coalition was {r1, r2}, r2 was lost and re-recruiting failed.
  const auto first = of_type(r, "awarded", "haul");
  ASSERT_GE(first.size(), 1u);
  ASSERT_EQ(first.front().robots, (std::vector<std::string>{"r1", "r2"}));
  bool short_of_members = false;
  for (const auto& e : of_type(r, "auction_cancelled", "haul"))
    short_of_members = short_of_members || (e.robots == std::vector<std::string>{"r1"} && e.reason.starts_with("could not fill"));
  ASSERT_TRUE(short_of_members) << "r1's re-recruit never failed: the join path was not needed";
  const auto weld = of_type(r, "task_achieved", "weld");
  ASSERT_EQ(weld.size(), 1u);

  // The join: requested by a welder the instant weld ended, and the coalition formed with it then.
  const auto asked = of_type(r, "join_requested", "haul");
  ASSERT_FALSE(asked.empty()) << "no robot acted on a join decision";
  EXPECT_DOUBLE_EQ(asked.front().t, weld.front().t);
  EXPECT_EQ(asked.front().auctioneer, "r1");
  EXPECT_TRUE(has({"r3", "r4"}, asked.front().robots.at(0)));
  ASSERT_GE(first.size(), 2u);
  const auto& formed = first.back();
  EXPECT_DOUBLE_EQ(formed.t, weld.front().t) << "the coalition waited for r1's periodic retry";
  ASSERT_EQ(formed.robots.size(), 2u);
  EXPECT_EQ(formed.robots[0], "r1");
  EXPECT_TRUE(has({"r3", "r4"}, formed.robots[1]));
  const auto done = of_type(r, "task_achieved", "haul");
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done.front().robots, formed.robots);
}

}  // namespace
