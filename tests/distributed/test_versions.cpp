// An agent of an older control protocol against this world, over real tcp: a version-1 Hello
// (control.proto before the challenge–response join) gets a refusal its own decoder reads,
// naming both versions, instead of silence until its timeout; the refusal says nothing about
// the config or the team, and the world goes on.
#include "dist_fixture.hpp"
#include "raw_peer.hpp"

#include <demir/distributed/config_hash.hpp>

#include <gtest/gtest.h>

namespace {

using namespace demir::test;

// One length-delimited protobuf field (tag and length below 128: one byte each).
std::string field(int number, const std::string& bytes) {
  return std::string(1, static_cast<char>(number << 3 | 2)) + static_cast<char>(bytes.size()) + bytes;
}

// What a version-1 agent sent: Frame{version: 1, hello: {robot: 1, config_hash: 2}}, the hash
// (hex FNV-1a 64 of the config) in the clear. Written by hand: field 2 of Hello is reserved now.
std::string v1_hello(const std::string& robot, const std::string& config_hash) {
  return std::string("\x08\x01", 2) + field(2, field(1, robot) + field(2, config_hash));
}

// The world's answer as a version-1 agent decodes it: one Frame of version 1 holding a Welcome.
control::Welcome v1_answer(RawPeer& peer) {
  const auto bytes = peer.next_bytes();
  EXPECT_TRUE(bytes) << "no answer: a version-1 agent would wait out its timeout";
  control::Frame f;
  if (!bytes || !f.ParseFromString(*bytes)) return {};
  EXPECT_EQ(f.version(), 1u) << "a version-1 agent drops a frame of any other version";
  EXPECT_TRUE(f.has_welcome());
  return f.welcome();
}

TEST(ControlVersions, AVersionOneHelloIsRefusedNamingBothVersionsAndNothingElse) {
  World w("version1", kWarmup, {"--agent-timeout", "2"});
  ASSERT_FALSE(w.endpoint.empty());
  // 16 hex digits, as version 1's FNV-1a 64 was: what the world must never echo.
  const std::string hash = demir::distributed::config_hash(demir::load_run_config(kWarmup)).substr(0, 16);

  RawPeer old_agent(w.endpoint, "r1#v1");
  old_agent.send_raw(v1_hello("r1", hash));
  const auto refusal = v1_answer(old_agent);
  EXPECT_FALSE(refusal.accepted());
  const std::string& why = refusal.error();
  EXPECT_NE(why.find("control protocol version 2"), std::string::npos) << why;
  EXPECT_NE(why.find("the agent version 1"), std::string::npos) << why;
  EXPECT_EQ(why.find("config mismatch"), std::string::npos) << why;

  // Before any proof, the refusal is the same whatever robot or hash the Hello names.
  RawPeer stranger(w.endpoint, "stranger#v1");
  stranger.send_raw(v1_hello("r9", std::string(16, '0')));
  EXPECT_EQ(v1_answer(stranger).error(), why);
  EXPECT_EQ(why.find("r1"), std::string::npos) << why;
  EXPECT_EQ(why.find(hash.substr(0, 8)), std::string::npos) << why;

  // The world goes on: the real agents join and the mission completes.
  std::vector<std::unique_ptr<Child>> agents;
  for (const char* r : {"r1", "r2", "r3", "r4"}) agents.push_back(w.agent(r));
  const auto code = w.child->wait(90);
  ASSERT_TRUE(code) << "the world did not finish";
  EXPECT_EQ(*code, 0) << slurp(w.out / "world.log");
  for (auto& a : agents) EXPECT_EQ(a->wait(20), 0);
  const auto d = json_of(w.out / "distributed.json");
  EXPECT_EQ(d["refused_hellos"], 2) << d.dump();
  EXPECT_EQ(d["malformed_frames"], 0) << d.dump();
  const auto log = slurp(w.out / "world.log");
  EXPECT_NE(log.find("refused an agent (connection r1#v1): " + why), std::string::npos) << log;
  EXPECT_EQ(log.find(hash), std::string::npos) << "the world's log shows the hash a version-1 Hello carried";
}

}  // namespace
