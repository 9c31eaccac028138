// `demir world` and `demir agent` with CURVE, as real processes over real tcp: the right keys
// achieve the mission; a key not in the set cannot join; a valid key claiming another robot is
// refused and counted.
#include "distributed/child.hpp"
#include "distributed/dist_fixture.hpp"
#include "security/curve_key.hpp"

#include <gtest/gtest.h>

namespace {

using namespace demir::test;

#define REQUIRE_CURVE() \
  if (!demir::distributed::curve_available()) GTEST_SKIP() << "libzmq built without CURVE (libsodium)"

// warmup.yaml with CURVE on, in `dir`, with keys for the world and the team in dir/keys,
// made by `demir keys generate --config`.
fs::path curve_config(const fs::path& dir) {
  std::string text = slurp(kWarmup);
  const auto mission = text.find("../missions/warmup.yaml");
  text.replace(mission, 23, DEMIR_SOURCE_DIR "/missions/warmup.yaml");
  text += "\ndistributed:\n  curve:\n    world_secret_key: keys/world.key\n    world_public_key: keys/world.pub\n"
          "    robot_keys_dir: keys\n";
  const fs::path config = dir / "curve.yaml";
  std::ofstream(config) << text;
  const int code = demir_cli("keys generate " + (dir / "keys").string() + " --config " + config.string() + " >/dev/null");
  EXPECT_EQ(code, 0);
  return config;
}

std::unique_ptr<Child> agent(const World& w, const fs::path& config, const std::string& robot,
                             const std::vector<std::string>& extra = {}, const std::string& log = "") {
  std::vector<std::string> args{"agent", config.string(), "--robot", robot, "--connect", w.endpoint};
  args.insert(args.end(), extra.begin(), extra.end());
  if (std::find(extra.begin(), extra.end(), "--timeout") == extra.end()) args.insert(args.end(), {"--timeout", "30"});
  return std::make_unique<Child>(args, (w.out / (log.empty() ? "agent-" + robot + ".log" : log)).string());
}

TEST(CurveEndToEnd, AgentsWithTheRightKeysAchieveTheMission) {
  REQUIRE_CURVE();
  const fs::path config = curve_config(fresh("curve_ok_cfg"));
  World w("curve_ok", config.string());
  ASSERT_FALSE(w.endpoint.empty()) << slurp(w.out / "world.log");
  std::vector<std::unique_ptr<Child>> agents;
  for (const char* r : {"r1", "r2", "r3", "r4"}) agents.push_back(agent(w, config, r));
  const auto code = w.child->wait(90);
  ASSERT_TRUE(code) << "the world did not finish";
  EXPECT_EQ(*code, 0) << slurp(w.out / "world.log");
  for (std::size_t i = 0; i < agents.size(); ++i) EXPECT_EQ(agents[i]->wait(10), 0) << "agent r" << i + 1;
  const auto d = json_of(w.out / "distributed.json");
  EXPECT_EQ(d["curve"], true) << d.dump();
  EXPECT_EQ(d["curve_refused"], 0) << d.dump();
  EXPECT_EQ(d["spoofed_hellos"], 0) << d.dump();
  EXPECT_EQ(d["refused_hellos"], 0) << d.dump();
  const auto events = events_of(w.out / "events.jsonl");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back()["type"], "mission_end");
  EXPECT_EQ(events.back()["achieved"], true);
}

TEST(CurveEndToEnd, AnAgentWhoseKeyIsNotInTheSetCannotJoin) {
  REQUIRE_CURVE();
  const fs::path dir = fresh("curve_stranger_cfg");
  const fs::path config = curve_config(dir);
  ASSERT_EQ(demir_cli("keys generate " + (dir / "stranger").string() + " --robots r4 >/dev/null"), 0);
  World w("curve_stranger", config.string(), {"--wait-agents", "4"});
  ASSERT_FALSE(w.endpoint.empty()) << slurp(w.out / "world.log");
  std::vector<std::unique_ptr<Child>> agents;
  for (const char* r : {"r1", "r2", "r3"}) agents.push_back(agent(w, config, r));
  auto stranger = agent(w, config, "r4", {"--key", (dir / "stranger/r4.key").string(), "--timeout", "6"});
  // The world gives up on r4 (bad input, exit 2) and says its handshakes were refused.
  const auto code = w.child->wait(30);
  ASSERT_TRUE(code) << "the world did not give up";
  EXPECT_EQ(*code, 2);
  const std::string log = slurp(w.out / "world.log");
  // Under load a slow good agent may miss the 4 s too: r4 must be among those named.
  const auto named = log.find("no agent joined for robot(s) ");
  ASSERT_NE(named, std::string::npos) << log;
  EXPECT_NE(log.substr(named, log.find('\n', named) - named).find("r4"), std::string::npos) << log;
  EXPECT_NE(log.find("CURVE handshake"), std::string::npos) << log;
  // The refused agent never heard from the world: it gives up on its own (exit 1), no hang, even
  // when the refusal came before its Hello was sent (a send on a refused socket never returns).
  EXPECT_EQ(stranger->wait(20), 1) << slurp(w.out / "agent-r4.log");
  EXPECT_NE(slurp(w.out / "agent-r4.log").find("the world at " + w.endpoint), std::string::npos)
      << slurp(w.out / "agent-r4.log");
}

TEST(CurveEndToEnd, AValidKeyClaimingAnotherRobotIsRefusedAndCounted) {
  REQUIRE_CURVE();
  const fs::path dir = fresh("curve_spoof_cfg");
  const fs::path config = curve_config(dir);
  World w("curve_spoof", config.string());
  ASSERT_FALSE(w.endpoint.empty()) << slurp(w.out / "world.log");
  // r1's key, claiming r2: the handshake succeeds (the key is known), the Hello does not.
  auto spoofer = agent(w, config, "r2", {"--key", (dir / "keys/r1.key").string()}, "spoofer.log");
  EXPECT_EQ(spoofer->wait(20), 2) << slurp(w.out / "spoofer.log");
  EXPECT_NE(slurp(w.out / "spoofer.log").find("CURVE key is robot 'r1''s"), std::string::npos) << slurp(w.out / "spoofer.log");
  // The real robots join afterwards, r2 included, and the run goes on.
  std::vector<std::unique_ptr<Child>> agents;
  for (const char* r : {"r1", "r2", "r3", "r4"}) agents.push_back(agent(w, config, r));
  const auto code = w.child->wait(90);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0) << slurp(w.out / "world.log");
  const auto d = json_of(w.out / "distributed.json");
  EXPECT_EQ(d["spoofed_hellos"], 1) << d.dump();
  EXPECT_EQ(d["refused_hellos"], 1) << d.dump();
  EXPECT_EQ(d["curve_refused"], 0) << d.dump();
}

}  // namespace
