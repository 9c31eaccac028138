// The control protocol's codec: the kernel's structs survive the trip exactly (the world's
// files are byte-compared with demir run's), and a frame a peer must not be trusted with is
// refused with a reason.
#include <demir/distributed/config_hash.hpp>
#include <demir/distributed/control_codec.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

using namespace demir::distributed;
namespace control = demir::control;

TEST(ControlCodec, RobotStateCommandAndEventRoundTripExactly) {
  demir::RobotState s;
  s.pose = {demir::Vec2(0.1 + 0.2, -3.0e-17), 3.141592653589793};
  s.linear = 0.075;
  s.angular = -1.0 / 3.0;
  s.proximity = {0.1, 0.2};
  s.proximity_angles = {-0.5, 0.5};
  s.held = "box1";
  s.seen = {{"box1", "box", {demir::Vec2(1, 2), 0.25}}};
  s.alive = false;
  control::RobotState ps;
  to_proto(s, ps);
  const auto back = from_proto(ps);
  EXPECT_EQ(back.pose.position, s.pose.position);
  EXPECT_EQ(back.pose.heading, s.pose.heading);
  EXPECT_EQ(back.linear, s.linear);
  EXPECT_EQ(back.angular, s.angular);
  EXPECT_EQ(back.proximity, s.proximity);
  EXPECT_EQ(back.proximity_angles, s.proximity_angles);
  EXPECT_EQ(back.held, "box1");
  ASSERT_EQ(back.seen.size(), 1u);
  EXPECT_EQ(back.seen[0].object, "box1");
  EXPECT_EQ(back.seen[0].kind, "box");
  EXPECT_EQ(back.seen[0].pose.heading, 0.25);
  EXPECT_FALSE(back.alive);

  demir::RobotCommand c{0.05, -0.1, demir::RobotCommand::Grip::release, "box2"};
  control::RobotCommand pc;
  to_proto(c, pc);
  const auto cb = from_proto(pc);
  EXPECT_EQ(cb.linear, c.linear);
  EXPECT_EQ(cb.angular, c.angular);
  EXPECT_EQ(cb.grip, c.grip);
  EXPECT_EQ(cb.grip_object, "box2");
  pc.set_grip(7);  // a value this build does not know: no grip, not undefined behaviour
  EXPECT_EQ(from_proto(pc).grip, demir::RobotCommand::Grip::none);

  demir::agent::Event e{.t = 12.35, .type = "bid", .task = "survey", .robots = {"r1", "r2"}, .cost = 0.0,
                        .reqno = 2, .previous = 1, .auctioneer = "r3", .reason = "x", .for_task = "y", .by = "r4",
                        .achieved = false};
  control::Event pe;
  to_proto(e, pe);
  const auto eb = from_proto(pe);
  EXPECT_EQ(eb.t, e.t);
  EXPECT_EQ(eb.type, e.type);
  EXPECT_EQ(eb.task, e.task);
  EXPECT_EQ(eb.robots, e.robots);
  EXPECT_EQ(eb.cost, e.cost) << "a cost of 0 must stay present";
  EXPECT_EQ(eb.reqno, e.reqno);
  EXPECT_EQ(eb.previous, e.previous);
  EXPECT_EQ(eb.auctioneer, e.auctioneer);
  EXPECT_EQ(eb.reason, e.reason);
  EXPECT_EQ(eb.for_task, e.for_task);
  EXPECT_EQ(eb.by, e.by);
  EXPECT_EQ(eb.achieved, e.achieved) << "achieved = false must stay present";
  control::Event empty;
  to_proto(demir::agent::Event{.t = 1, .type = "task_started"}, empty);
  const auto none = from_proto(empty);
  EXPECT_FALSE(none.cost || none.reqno || none.previous || none.achieved) << "absent fields must stay absent";
}

TEST(ControlCodec, RefusesWhatAPeerMustNotBeTrustedWith) {
  control::Frame f;
  f.mutable_hello()->set_robot("r1");
  const std::string good = encode(f);
  ASSERT_TRUE(decode(good));
  EXPECT_EQ(decode(good).frame->hello().robot(), "r1");

  const auto big = decode(good, good.size() - 1);
  EXPECT_FALSE(big);
  EXPECT_NE(big.error.find("oversized"), std::string::npos) << big.error;

  const auto junk = decode("\xff\xff\xff\xff garbage");
  EXPECT_FALSE(junk);
  EXPECT_NE(junk.error.find("not a control frame"), std::string::npos) << junk.error;

  control::Frame v = f;
  v.set_version(kControlVersion + 1);
  const auto other = decode(v.SerializeAsString());  // not encode(): it would set the version
  EXPECT_FALSE(other);
  EXPECT_NE(other.error.find("version"), std::string::npos) << other.error;

  control::Frame nobody;
  const auto no_body = decode(encode(nobody));
  EXPECT_FALSE(no_body);
  EXPECT_NE(no_body.error.find("without a body"), std::string::npos) << no_body.error;
}

TEST(ConfigHash, IgnoresLayoutAndTheDistributedBlockButNotContent) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(DEMIR_DIST_WORK_DIR) / "hash";
  fs::create_directories(dir);
  const std::string base = std::string("mission: ") + DEMIR_SOURCE_DIR + "/missions/warmup.yaml\n"
                           "team:\n  - {id: r1, capabilities: [camera, gripper]}\n  - {id: r2, capabilities: [gripper]}\n"
                           "  - {id: r3, capabilities: [camera]}\n";
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return demir::load_run_config((dir / name).string());
  };
  const auto a = config_hash(write("a.yaml", base + "seed: 1\n"));
  const auto b = config_hash(write("b.yaml", "# a comment\n" + base + "seed:   1   # same\ndistributed: {bind: 'tcp://*:7000'}\n"));
  const auto c = config_hash(write("c.yaml", base + "seed: 2\n"));
  EXPECT_EQ(a.size(), 64u);
  EXPECT_EQ(a, b) << "comments, spacing and distributed: must not count";
  EXPECT_NE(a, c) << "a different value must";
}

}  // namespace
