// Distributed mode under failure and attack, with the real executables over real tcp: a
// kill -9'd agent leaves a dead brain that the others presume failed; bad peers (malformed
// frames, unknown robot, other config, second agent for a robot, spoofed sender) are refused,
// counted and dropped while the run goes on.
#include "child.hpp"
#include "dist_fixture.hpp"
#include "raw_peer.hpp"

#include <demir/protocol/codec.hpp>

#include <gtest/gtest.h>
#include <zmq.hpp>

#include <thread>

namespace {

using namespace demir::test;
namespace control = demir::control;

int count(const std::vector<nlohmann::json>& events, const std::string& type, const std::string& robot) {
  int n = 0;
  for (const auto& e : events)
    if (e["type"] == type && e.contains("robots") && e["robots"].size() == 1 && e["robots"][0] == robot) ++n;
  return n;
}

TEST(DistributedFailures, KillNineOfAnAgentLeavesTheMissionAchieved) {
  // Paced to 100x wall time, so that the run is still going when the agent is killed.
  World w("kill9", kWarmup, {"--agent-timeout", "1", "--realtime-factor", "100"});
  ASSERT_FALSE(w.endpoint.empty());
  std::vector<std::unique_ptr<Child>> agents;
  for (const char* r : {"r1", "r2", "r3", "r4"}) agents.push_back(w.agent(r));
  // Once all four have joined and the run has begun.
  ASSERT_TRUE(w.wait_joined({"r1", "r2", "r3", "r4"})) << slurp(w.out / "world.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(900));  // ~60 s simulated after joining
  ASSERT_FALSE(agents[3]->wait(0)) << "r4's agent ended before it could be killed";
  ::kill(agents[3]->pid(), SIGKILL);
  const auto code = w.child->wait(90);
  ASSERT_TRUE(code) << "the world did not finish";
  EXPECT_EQ(*code, 0) << slurp(w.out / "world.log");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(agents[static_cast<std::size_t>(i)]->wait(10), 0) << "agent r" << i + 1;

  const auto d = json_of(w.out / "distributed.json");
  ASSERT_EQ(d["dead_agents"].size(), 1u) << d.dump();
  EXPECT_EQ(d["dead_agents"][0]["robot"], "r4");
  const double died = d["dead_agents"][0]["t"];
  const auto events = events_of(w.out / "events.jsonl");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back()["type"], "mission_end");
  EXPECT_EQ(events.back()["achieved"], true);
  // The others presumed r4 failed after its silence, and no robot_failed was invented for it.
  EXPECT_GT(count(events, "robot_presumed_failed", "r4"), 0) << "nobody presumed r4 failed";
  EXPECT_EQ(count(events, "robot_failed", "r4"), 0);
  // r4 held a task when it died, and that task was auctioned again after the presumption.
  std::string held;
  double presumed = -1;
  for (const auto& e : events) {
    const double t = e["t"];
    if (t <= died && e["type"] == "awarded" && e["robots"].dump().find("\"r4\"") != std::string::npos) held = e["task"];
    if (t <= died && e["type"] == "task_achieved" && e["task"] == held) held.clear();
    if (presumed < 0 && e["type"] == "robot_presumed_failed" && e["robots"][0] == "r4") presumed = t;
  }
  ASSERT_FALSE(held.empty()) << "r4 held no task when killed at t = " << died << ": kill later";
  bool reauctioned = false;
  for (const auto& e : events)
    if (e["t"] >= presumed && e["type"] == "auction_opened" && e["task"] == held) reauctioned = true;
  EXPECT_TRUE(reauctioned) << held << " was not auctioned again after r4 was presumed failed";
}

TEST(DistributedFailures, BadPeersAreRefusedCountedAndDroppedWhileTheRunGoesOn) {
  World w("bad_peers", kWarmup, {"--agent-timeout", "2"});
  ASSERT_FALSE(w.endpoint.empty());
  const std::string hash = warmup_hash();

  // Garbage, two parts, a body agents may not send: counted, dropped. A Hello of another
  // version: refused (test_versions.cpp).
  RawPeer junk(w.endpoint);
  junk.send_raw("\xff\xfe not protobuf");
  junk.s.send(zmq::str_buffer("a"), zmq::send_flags::sndmore);
  junk.s.send(zmq::str_buffer("b"), zmq::send_flags::none);
  control::Frame v;
  v.mutable_hello()->set_robot("r1");
  v.set_version(99);
  junk.send_raw(v.SerializeAsString());
  control::Frame reply_unbound;
  reply_unbound.mutable_reply()->set_seq(1);
  junk.send(reply_unbound);  // a Reply from a connection that is no robot

  // Hellos the world must refuse, each with its reason.
  RawPeer stranger(w.endpoint, "stranger");
  const auto unknown = stranger.hello("r9", hash);
  EXPECT_FALSE(unknown.accepted());
  EXPECT_NE(unknown.error().find("no robot 'r9'"), std::string::npos) << unknown.error();
  RawPeer forger(w.endpoint, "forger");
  const auto mismatch = forger.hello("r1", std::string(32, 'x'));
  EXPECT_FALSE(mismatch.accepted());
  EXPECT_NE(mismatch.error().find("config mismatch"), std::string::npos) << mismatch.error();

  // The real agents; then a second agent for r1, which must be refused.
  std::vector<std::unique_ptr<Child>> agents;
  for (const char* r : {"r1", "r2", "r3", "r4"}) agents.push_back(w.agent(r));
  ASSERT_TRUE(w.wait_joined({"r1"})) << "the real r1 never joined:\n" << slurp(w.out / "world.log");
  RawPeer twin(w.endpoint, "twin");
  const auto second = twin.hello("r1", hash);
  EXPECT_FALSE(second.accepted());
  EXPECT_TRUE(second.error().find("already joined") != std::string::npos ||
              second.error().find("run has begun") != std::string::npos)
      << second.error();

  const auto code = w.child->wait(90);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0) << slurp(w.out / "world.log");
  const auto d = json_of(w.out / "distributed.json");
  EXPECT_EQ(d["malformed_frames"], 2) << d.dump();
  EXPECT_EQ(d["unbound_frames"], 1) << d.dump();
  EXPECT_EQ(d["refused_hellos"], 4) << d.dump();
  EXPECT_TRUE(d["dead_agents"].empty()) << d.dump();
  const auto log = slurp(w.out / "world.log");
  EXPECT_NE(log.find("not a control frame"), std::string::npos) << log;
  EXPECT_NE(log.find("version 99"), std::string::npos) << log;
}

TEST(DistributedFailures, AgentsWithAnUnknownRobotOrAnotherConfigExitTwo) {
  World w("bad_agents", kWarmup, {"--wait-agents", "3"});
  ASSERT_FALSE(w.endpoint.empty());
  auto nobody = w.agent("nobody");
  EXPECT_EQ(nobody->wait(20), 2);
  EXPECT_NE(slurp(w.out / "agent-nobody.log").find("no robot 'nobody' in the team"), std::string::npos)
      << slurp(w.out / "agent-nobody.log");

  // The same team and mission with another heartbeat period: refused by the world at Hello.
  const auto other = fresh("bad_agents_config") / "warmup_other.yaml";
  std::string text = slurp(kWarmup);
  const auto at = text.find("heartbeat_period: 1.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 21, "heartbeat_period: 2.0");
  const auto mission = text.find("../missions/warmup.yaml");
  ASSERT_NE(mission, std::string::npos);
  text.replace(mission, 23, DEMIR_SOURCE_DIR "/missions/warmup.yaml");
  std::ofstream(other) << text;
  auto mismatched = w.agent("r2", other.string());
  EXPECT_EQ(mismatched->wait(20), 2);
  EXPECT_NE(slurp(w.out / "agent-r2.log").find("config mismatch"), std::string::npos) << slurp(w.out / "agent-r2.log");

  // Nobody else joins: the world gives up naming every missing robot, with exit status 2.
  const auto code = w.child->wait(20);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 2);
  EXPECT_NE(slurp(w.out / "world.log").find("r1, r2, r3, r4"), std::string::npos) << slurp(w.out / "world.log");
}

TEST(DistributedFailures, SpoofedOutboxMessagesAreDroppedAndASilentAgentDies) {
  World w("spoof", kWarmup, {"--agent-timeout", "1"});
  ASSERT_FALSE(w.endpoint.empty());
  // r4 is a hand-driven peer: it joins properly, then answers its first Step with one message
  // claiming to come from r1 and one the kernel codec refuses, then falls silent.
  RawPeer r4(w.endpoint, "r4#raw");
  ASSERT_TRUE(r4.hello("r4", warmup_hash()).accepted());
  std::vector<std::unique_ptr<Child>> agents;
  for (const char* r : {"r1", "r2", "r3"}) agents.push_back(w.agent(r));
  bool stepped = false;
  while (!stepped) {
    auto f = r4.next(10000);
    ASSERT_TRUE(f && f->has_request()) << "no request for r4";
    control::Frame out;
    out.mutable_reply()->set_seq(f->request().seq());
    if (f->request().has_step()) {
      demir::protocol::Message m;
      m.sender = "r1";
      m.seq = 1;
      m.time = f->request().step().now();
      m.body = demir::protocol::Status{};
      auto* o = out.mutable_reply()->add_messages();
      o->set_payload(demir::protocol::encode(m));
      out.mutable_reply()->add_messages()->set_payload("not the kernel codec");
      stepped = true;
    }
    r4.send(out);
  }
  const auto code = w.child->wait(90);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0) << slurp(w.out / "world.log");
  const auto d = json_of(w.out / "distributed.json");
  EXPECT_EQ(d["spoofed_messages"], 1) << d.dump();
  EXPECT_EQ(d["bad_payloads"], 1) << d.dump();
  ASSERT_EQ(d["dead_agents"].size(), 1u) << d.dump();
  EXPECT_EQ(d["dead_agents"][0]["robot"], "r4");
  EXPECT_NE(slurp(w.out / "world.log").find("claims sender 'r1'"), std::string::npos);
}

}  // namespace
