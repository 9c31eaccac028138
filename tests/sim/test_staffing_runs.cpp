// Staffing through the real runner and agents: a task whose slots only a matching can fill
// (a versatile robot must take the slot nobody else can), in either team order.
#include "sim_fixture.hpp"

using namespace demir;
using namespace demir::test;

namespace {

RunConfig two_slots(const std::string& name, const std::string& team) {
  return config_from(name, "team:\n" + team + R"(world: abstract
time_step: 0.1
time_limit: 120
)",
                     R"(
mission: {name: two_slots}
tasks:
  - {id: T, type: work, slots: [{capabilities: [x]}, {capabilities: [y]}], relinfo: {duration: 5}}
)");
}

void expect_achieved_by_both(const RunConfig& cfg, const std::string& name) {
  const auto r = run_checked(cfg, {}, name);
  ASSERT_TRUE(r.achieved) << r.reason;
  const auto done = of_type(r, "task_achieved", "T");
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].robots, (std::vector<std::string>{"r1", "r2"}));
  EXPECT_LT(done[0].t, 30.0);
}

TEST(StaffingRuns, TwoSlotsAchievedWithTheVersatileRobotListedFirst) {
  expect_achieved_by_both(two_slots("two_slots_xy_first", "  - {id: r1, capabilities: [x, y]}\n  - {id: r2, capabilities: [x]}\n"),
                          "two_slots_xy_first");
}

TEST(StaffingRuns, TwoSlotsAchievedWithTheVersatileRobotListedLast) {
  expect_achieved_by_both(two_slots("two_slots_xy_last", "  - {id: r2, capabilities: [x]}\n  - {id: r1, capabilities: [x, y]}\n"),
                          "two_slots_xy_last");
}

// The stop rule judges the robots still alive by the same rule as validation, capacity
// included: once the only robot with enough capacity for the task fails, the run says so
// instead of waiting for its time limit.
TEST(StaffingRuns, UnachievableOnceTheOnlyRobotWithEnoughCapacityFails) {
  const auto cfg = config_from("capacity_left", R"(team:
  - {id: r1, capabilities: [x], capacity: 10}
  - {id: r2, capabilities: [x], capacity: 1}
world: abstract
time_step: 0.1
time_limit: 120
)",
                               R"(
mission: {name: capacity_left}
tasks:
  - {id: T, type: work, reqcap: [x], reqcs: 5, relinfo: {duration: 50}}
)");
  sim::RunOptions opt;
  opt.failures = {{"r1", 2.0}};
  const auto r = run_checked(cfg, opt, "capacity_left");
  EXPECT_FALSE(r.achieved);
  EXPECT_EQ(r.reason, "unachievable: no robots left for T");
  EXPECT_LT(r.end_time, 3.0);
}

}  // namespace
