// A coalition formed during an instant's message rounds starts at that instant (Agent::
// wants_step): with zero latency a precedence link costs no time step, so a chain's makespan is
// the sum of its durations whatever the step (issue 4: "a schedule's makespan measures the
// decisions, not the protocol"). Before, each link cost one to two steps.
#include "sim/sim_fixture.hpp"

#include <gtest/gtest.h>

namespace {

using namespace demir;
using namespace demir::test;

RunConfig chain(double step) {
  return config_from("chain_" + std::to_string(step), R"(
team:
  - {id: r1, capabilities: [lift]}
  - {id: r2, capabilities: [lift]}
world: abstract
transport: ideal
time_step: )" + std::to_string(step) + R"(
time_limit: 100
)",
                     R"(
mission: {name: chain}
tasks:
  - {id: a, type: work, reqcap: [lift], reqno: 2, relinfo: {duration: 2}}
  - {id: b, type: work, reqcap: [lift], reqno: 1, deps: [a], relinfo: {duration: 3}}
  - {id: c, type: work, reqcap: [lift], reqno: 2, deps: [b], relinfo: {duration: 4}}
)");
}

double started(const sim::RunResult& r, const std::string& task) {
  for (const auto& e : r.events)
    if (e.type == "task_started" && e.task == task) return e.t;
  return -1.0;
}

TEST(SameInstant, AChainsMakespanIsTheSumOfItsDurationsAtAnyStep) {
  for (const double step : {1.0, 0.5, 0.1}) {
    SCOPED_TRACE("time step " + std::to_string(step));
    const auto r = run_checked(chain(step), {}, "same_instant_" + std::to_string(step));
    ASSERT_TRUE(r.achieved) << r.reason;
    EXPECT_NEAR(started(r, "a"), 0.0, 1e-6);
    EXPECT_NEAR(started(r, "b"), 2.0, 1e-6) << "b starts when a is achieved";
    EXPECT_NEAR(started(r, "c"), 5.0, 1e-6);
    EXPECT_NEAR(r.completion_time, 9.0, 1e-6);
  }
}

}  // namespace
