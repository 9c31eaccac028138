// A distributed run over real links: the world in one network namespace, the four agents of
// warmup spread over three others, each on its own veth link. One link goes down for longer
// than the world's agent timeout and the agents' failure timeout, then comes back: the mission
// completes, the run's events pass the invariant checker, and the outputs name the robot whose
// agent was cut off (docs/distributed.md, Failures). Skips where namespaces cannot be made.
#include "child.hpp"
#include "dist_fixture.hpp"
#include "netns.hpp"
#include "support/checked_run.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace {

using namespace demir::test;

TEST(NetworkNamespaces, AnAgentCutOffLongerThanTheTimeoutsIsPresumedFailedAndTheMissionCompletes) {
  if (const auto why = Lab::unavailable(); !why.empty()) GTEST_SKIP() << "no network namespaces: " << why;
  Lab lab(3);
  ASSERT_TRUE(lab.ok()) << lab.error();

  const auto out = fresh("netns");
  // Paced (25x wall time: the mission takes about 6 s) so that the run is still going when the
  // link comes back; the agent timeout (1 s) is what the cut must outlast on the world's side,
  // failure_timeout (5 s simulated, 0.2 s wall) on the agents'.
  Child world({"world", kWarmup, "--bind", "tcp://*:0", "--insecure", "--out", out.string(), "--deterministic-summary",
               "--wait-agents", "20", "--agent-timeout", "1", "--realtime-factor", "25"},
              (out / "world.log").string(), lab.world());
  const std::string line = world.read_line();
  ASSERT_EQ(line.rfind("endpoint tcp://0.0.0.0:", 0), 0u) << line << slurp(out / "world.log");
  const std::string port = line.substr(line.rfind(':') + 1);

  // r1 on host 1, r2 and r3 on host 2, r4 alone on host 3 (the one cut off).
  const std::vector<std::pair<std::string, int>> placement{{"r1", 1}, {"r2", 2}, {"r3", 2}, {"r4", 3}};
  std::vector<std::unique_ptr<Child>> agents;
  for (const auto& [robot, host] : placement)
    agents.push_back(std::make_unique<Child>(
        std::vector<std::string>{"agent", kWarmup, "--robot", robot, "--connect",
                                 "tcp://" + Lab::world_address(host) + ":" + port, "--timeout", "30"},
        (out / ("agent-" + robot + ".log")).string(), lab.host(host)));

  // Cut host 3 once every agent has joined and the run has gone a little way.
  ASSERT_TRUE(wait_joined(out / "world.log", {"r1", "r2", "r3", "r4"})) << slurp(out / "world.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_FALSE(world.wait(0)) << "the run ended before the link was cut:\n" << slurp(out / "world.log");
  ASSERT_TRUE(lab.cut(3)) << lab.error();
  std::this_thread::sleep_for(std::chrono::seconds(3));
  ASSERT_FALSE(world.wait(0)) << "the run ended while the link was down: cut earlier or pace slower";
  ASSERT_TRUE(lab.heal(3)) << lab.error();

  const auto code = world.wait(60);
  ASSERT_TRUE(code) << "the world did not finish";
  EXPECT_EQ(*code, 0) << slurp(out / "world.log");
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(agents[i]->wait(10), 0) << placement[i].first;
  // r4's agent may or may not hear the Shutdown after its link comes back (TCP backs off while
  // the link is down); either way it must not outlive the test. Its Child kills it.

  // Who was cut off: the world's dead agents, the summary, and the other agents' presumption.
  const auto d = json_of(out / "distributed.json");
  ASSERT_EQ(d["dead_agents"].size(), 1u) << d.dump();
  EXPECT_EQ(d["dead_agents"][0]["robot"], "r4");
  const auto summary = json_of(out / "summary.json");
  EXPECT_TRUE(summary["robots"]["r4"].contains("agent_lost")) << summary.dump();
  EXPECT_FALSE(summary["robots"]["r1"].contains("agent_lost")) << summary.dump();
  const auto events = events_of(out / "events.jsonl");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back()["type"], "mission_end");
  EXPECT_EQ(events.back()["achieved"], true);
  bool presumed_r4 = false, presumed_other = false;
  for (const auto& e : events)
    if (e["type"] == "robot_presumed_failed")
      (e["robots"] == nlohmann::json::array({"r4"}) ? presumed_r4 : presumed_other) = true;
  EXPECT_TRUE(presumed_r4) << "nobody presumed r4 failed";
  EXPECT_FALSE(presumed_other) << "a robot whose link stayed up was presumed failed";

  const auto cfg = demir::load_run_config(kWarmup);
  const auto violations = expect_invariants(out / "events.jsonl", cfg, invariant_options(cfg));
  EXPECT_TRUE(violations.empty());
}

}  // namespace
