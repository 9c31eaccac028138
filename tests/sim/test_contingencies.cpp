// Contingencies through the real runner and agents, with a scripted transport that loses,
// duplicates or delays chosen messages (Sec. IV-C precaution routines).
#include "scripted_transport.hpp"
#include "sim_fixture.hpp"

using namespace demir;
using namespace demir::test;
using protocol::Message;

namespace {

sim::RunOptions with(std::shared_ptr<ScriptedTransport> t) {
  sim::RunOptions o;
  o.transport = std::move(t);
  return o;
}

TEST(Contingency, LostAwardIsRetransmittedOnTheNextHeartbeat) {
  auto net = std::make_shared<ScriptedTransport>();
  net->add({[](const Message& m, const std::string& to, double) {
              return is<protocol::Award>(m) && std::get<protocol::Award>(m.body).task == "clear_path" && to == "r4";
            },
            ScriptedTransport::Action::drop, 0.0, 1});
  const auto r = run_checked(warmup(), with(net), "lost_award");
  EXPECT_EQ(net->applied(), 1);
  EXPECT_TRUE(r.achieved) << r.reason;
  const auto awarded = of_type(r, "awarded", "clear_path");
  ASSERT_EQ(awarded.size(), 1u);
  // The coalition formed only when r4 got the repeated award, one heartbeat later.
  EXPECT_GE(awarded[0].t, 1.0);
  EXPECT_EQ(awarded[0].robots, (std::vector<std::string>{"r2", "r4"}));
}

TEST(Contingency, DuplicatedMessagesChangeNothing) {
  const auto baseline = run_checked(warmup(), {}, "duplicates_baseline");
  auto net = std::make_shared<ScriptedTransport>();
  net->add({[](const Message&, const std::string&, double) { return true; }, ScriptedTransport::Action::duplicate});
  const auto r = run_checked(warmup(), with(net), "duplicates");
  EXPECT_GT(net->applied(), 100);
  EXPECT_TRUE(r.achieved);
  ASSERT_EQ(r.events.size(), baseline.events.size());
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    EXPECT_EQ(r.events[i].type, baseline.events[i].type) << i;
    EXPECT_EQ(r.events[i].task, baseline.events[i].task) << i;
    EXPECT_EQ(r.events[i].robots, baseline.events[i].robots) << i;
    EXPECT_DOUBLE_EQ(r.events[i].t, baseline.events[i].t) << i;
  }
}

TEST(Contingency, LateBidIsIgnoredAndTheAuctionGoesOn) {
  auto cfg = warmup();
  cfg.agent.auction_deadline = 0.5;
  auto net = std::make_shared<ScriptedTransport>();
  net->add({[](const Message& m, const std::string&, double) { return is<protocol::Bid>(m) && m.sender == "r1"; },
            ScriptedTransport::Action::delay, 2.0});
  const auto r = run_checked(cfg, with(net), "late_bid");
  EXPECT_TRUE(r.achieved) << r.reason;
  // r1's bid for r3's survey auction arrived after the auction had closed.
  const auto awarded = of_type(r, "awarded", "survey");
  ASSERT_EQ(awarded.size(), 1u);
  EXPECT_EQ(awarded[0].robots, std::vector<std::string>{"r3"});
  bool late = false;
  for (const auto& d : net->delivered_log())
    if (is<protocol::Bid>(d.message) && d.message.sender == "r1" && d.to == "r3" &&
        std::get<protocol::Bid>(d.message.body).task == "survey")
      late = late || d.at > awarded[0].t;
  EXPECT_TRUE(late) << "the scenario did not produce a late bid";
}

TEST(Contingency, AuctioneerDyingMidAuction) {
  // r2 announces clear_path at t = 0 and dies before its 2 s deadline; the others presume it
  // failed after the timeout, drop its auction, and staff clear_path without it.
  auto cfg = warmup();
  cfg.agent.auction_deadline = 2.0;
  sim::RunOptions opt;
  opt.failures = {{"r2", 1.0}};
  const auto r = run_checked(cfg, opt, "auctioneer_dies");
  EXPECT_TRUE(r.achieved) << r.reason;
  EXPECT_FALSE(of_type(r, "robot_presumed_failed").empty());
  bool opened_by_r2 = false;
  for (const auto& e : of_type(r, "auction_opened", "clear_path")) opened_by_r2 = opened_by_r2 || e.robots[0] == "r2";
  EXPECT_TRUE(opened_by_r2) << "the scenario did not start with r2's auction";
  for (const auto& e : of_type(r, "task_started", "clear_path")) EXPECT_FALSE(has(e.robots, "r2"));
  for (const auto& e : of_type(r, "awarded")) EXPECT_NE(e.auctioneer, "r2");
}

TEST(Contingency, CoalitionMemberDyingMidTaskIsReplaced) {
  // clear_path runs from about t = 37 to 67 with r2 and r4; r4 dies at 45.
  sim::RunOptions opt;
  opt.failures = {{"r4", 45.0}};
  const auto r = run_checked(warmup(), opt, "member_dies");
  EXPECT_TRUE(r.achieved) << r.reason;
  const auto stopped = of_type(r, "task_stopped", "clear_path");
  ASSERT_FALSE(stopped.empty());
  EXPECT_NE(stopped[0].reason.find("member lost"), std::string::npos) << stopped[0].reason;
  const auto started = of_type(r, "task_started", "clear_path");
  ASSERT_GE(started.size(), 2u);
  EXPECT_EQ(started.back().robots, (std::vector<std::string>{"r1", "r2"}));
  EXPECT_GT(started.back().t, 45.0 + warmup().agent.failure_timeout);
}

TEST(Contingency, ReqnoIncreaseDuringExecutionRecruitsMore) {
  const auto cfg = config_from("grow", R"(
team:
  - {id: r1, capabilities: [arm]}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [arm]}
world: abstract
agent: {heartbeat_period: 1.0, failure_timeout: 5.0}
time_step: 0.1
time_limit: 100
)",
                               R"(
mission: {name: grow}
tasks:
  - {id: first, type: work, reqcap: [arm], relinfo: {duration: 3}}
  - {id: lift, type: grow, reqcap: [arm], deps: [first], relinfo: {duration: 4, needs: 2}}
)");
  const auto r = run_checked(cfg, {}, "reqno_grows");
  EXPECT_TRUE(r.achieved) << r.reason;
  const auto changed = of_type(r, "reqno_changed", "lift");
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].reqno, 2);
  EXPECT_EQ(changed[0].previous, 1);
  const auto started = of_type(r, "task_started", "lift");
  ASSERT_GE(started.size(), 2u);
  EXPECT_EQ(started.front().robots.size(), 1u);
  EXPECT_EQ(started.back().robots.size(), 2u);
  EXPECT_EQ(of_type(r, "task_stopped", "lift").size(), 1u);
  const auto achieved = of_type(r, "task_achieved", "lift");
  ASSERT_EQ(achieved.size(), 1u);
  EXPECT_EQ(achieved[0].robots.size(), 2u);
}

TEST(Contingency, TwoRobotsExecutingTheSameTaskResolveByCost) {
  // r1 and r2 cannot hear each other for the first 5 s: both claim `inspect` and start it.
  // Once their heartbeats get through, the costlier execution (r2, farther away) stops.
  const auto cfg = config_from("partition", R"(
team:
  - {id: r1, capabilities: [camera], start: {position: [1.0, 1.0], heading: 0.0}}
  - {id: r2, capabilities: [camera], start: {position: [1.5, 1.0], heading: 3.14159}}
world: kinematic
agent: {heartbeat_period: 1.0, failure_timeout: 8.0}
time_limit: 100
)",
                               R"(
mission: {name: partition}
arena: {size: [3, 3]}
tasks:
  - {id: inspect, type: work, reqcap: [camera], relinfo: {duration: 20, location: [1.2, 1.0]}}
)");
  auto net = std::make_shared<ScriptedTransport>();
  net->add({[](const Message&, const std::string&, double now) { return now < 5.0; }, ScriptedTransport::Action::drop});
  const auto r = run_checked(cfg, with(net), "duplicate_execution", 10.0);
  EXPECT_TRUE(r.achieved) << r.reason;
  const auto started = of_type(r, "task_started", "inspect");
  ASSERT_EQ(started.size(), 2u) << "the partition did not make both start";
  const auto stopped = of_type(r, "task_stopped", "inspect");
  ASSERT_EQ(stopped.size(), 1u);
  EXPECT_EQ(stopped[0].robots, std::vector<std::string>{"r2"});
  EXPECT_NE(stopped[0].reason.find("duplicate"), std::string::npos);
  EXPECT_LT(stopped[0].t, 7.0);
  const auto achieved = of_type(r, "task_achieved", "inspect");
  ASSERT_EQ(achieved.size(), 1u);
  EXPECT_EQ(achieved[0].robots, std::vector<std::string>{"r1"});
}

RunConfig switching_config(double margin) {
  auto cfg = config_from("switching", R"(
team:
  - {id: r1, capabilities: [x], start: {position: [1.0, 1.0], heading: 0.0}}
  - {id: r2, capabilities: [y], start: {position: [4.0, 4.0], heading: 0.0}}
world: kinematic
time_limit: 300
)",
                         R"(
mission: {name: switching}
arena: {size: [5, 5]}
tasks:
  - {id: far, type: work, reqcap: [x], relinfo: {duration: 5, location: [4.5, 1.0]}}
  - {id: gate, type: work, reqcap: [y], relinfo: {duration: 1}}
  - {id: near, type: work, reqcap: [x], deps: [gate], relinfo: {duration: 5, location: [1.2, 1.0]}}
)");
  cfg.agent.switch_margin = margin;
  return cfg;
}

TEST(Contingency, RobotYieldsItsTaskForAMuchCheaperOne) {
  // r1 heads for `far` (~50 s away); at t = 1 `near` (~7 s) becomes active: r1 switches, and
  // `far`, open again, is auctioned afterwards.
  const auto r = run_checked(switching_config(0.2), {}, "switching");
  EXPECT_TRUE(r.achieved) << r.reason;
  const auto y = of_type(r, "yielded", "far");
  ASSERT_EQ(y.size(), 1u);
  EXPECT_EQ(y[0].for_task, "near");
  EXPECT_LT(y[0].t, 2.0);
  EXPECT_GE(of_type(r, "awarded", "far").size(), 2u);
  EXPECT_LT(r.completion_time, 70.0);
}

TEST(Contingency, SwitchMarginKeepsTheCurrentTask) {
  // 0.95: the new task must cost under 5 % of what remains; ~7 s against ~50 s is not enough.
  const auto r = run_checked(switching_config(0.95), {}, "no_switching");
  EXPECT_TRUE(r.achieved) << r.reason;
  EXPECT_TRUE(of_type(r, "yielded").empty());
  EXPECT_GT(r.completion_time, 90.0);
}

// The leader's Start is lost to r2, and the leader r1 crashes before r2's repeated Ready can get
// it again; r3 had it and executes. When r2 and r3 presume r1 failed, r2 leads (lowest id) without
// knowing the coalition had started: it must still say the coalition stopped before it regathers,
// or the log keeps r2 and r3 in the first coalition (campaign seed 9, run2423: `exclusive` at the
// regathered start and `short` at its achievement; run1972).
TEST(Contingency, ANewLeaderThatMissedTheStartSaysTheCoalitionStopped) {
  const auto cfg = config_from("missed_start", R"(
team:
  - {id: r1, capabilities: [arm]}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [arm]}
  - {id: r4, capabilities: [arm]}
world: abstract
agent: {heartbeat_period: 1.0, failure_timeout: 5.0}
time_step: 0.1
time_limit: 200
)",
                               R"(
mission: {name: missed_start}
tasks:
  - {id: lift, type: work, reqcap: [arm], reqno: 3, relinfo: {duration: 20}}
)");
  auto net = std::make_shared<ScriptedTransport>();
  net->add({[](const Message& m, const std::string& to, double) { return is<protocol::Start>(m) && to == "r2"; },
            ScriptedTransport::Action::drop, 0.0, 1});
  auto opt = with(net);
  opt.failures = {{"r1", 0.5}};
  const auto r = run_checked(cfg, opt, "missed_start");
  EXPECT_TRUE(r.achieved) << r.reason;
  // The scenario: r1 started {r1, r2, r3} before it failed, and r2 never heard that Start.
  EXPECT_EQ(net->applied(), 1);
  const auto started = of_type(r, "task_started", "lift");
  ASSERT_GE(started.size(), 2u);
  EXPECT_EQ(started.front().robots, (std::vector<std::string>{"r1", "r2", "r3"}));
  EXPECT_LT(started.front().t, 0.5);
  for (const auto& d : net->delivered_log())
    EXPECT_FALSE(is<protocol::Start>(d.message) && d.to == "r2" && d.message.sender == "r1") << "r2 heard r1's Start";
  // r2 says the first coalition stopped before the next one starts.
  const auto stopped = of_type(r, "task_stopped", "lift");
  ASSERT_FALSE(stopped.empty());
  EXPECT_EQ(stopped.front().reason, "member lost: r1");
  EXPECT_LE(stopped.front().t, started[1].t);
}

// r1 achieves first; its Achieved is lost to r2, and r1 announces then (and takes) second, whose
// predecessor is first, and fails before its next status would tell r2 about first. The announce
// says first is achieved (r1 could only select second once it was): r2 must not do first again
// (campaign seed 1, run5966: `final`).
TEST(Contingency, AnAnnounceOfASuccessorTellsItsPredecessorsAchieved) {
  const auto cfg = config_from("lost_predecessor", R"(
team:
  - {id: r1, capabilities: [arm]}
  - {id: r2, capabilities: [arm]}
world: abstract
agent: {heartbeat_period: 1.0, failure_timeout: 5.0}
time_step: 0.1
time_limit: 200
)",
                               R"(
mission: {name: lost_predecessor}
tasks:
  - {id: first, type: work, reqcap: [arm], relinfo: {duration: 2.45}}
  - {id: second, type: work, reqcap: [arm], deps: [first], relinfo: {duration: 5}}
)");
  auto net = std::make_shared<ScriptedTransport>();
  net->add({[](const Message& m, const std::string& to, double) { return is<protocol::Achieved>(m) && to == "r2"; },
            ScriptedTransport::Action::drop, 0.0, 1});
  auto opt = with(net);
  opt.failures = {{"r1", 2.9}};
  const auto r = run_checked(cfg, opt, "lost_predecessor");
  EXPECT_TRUE(r.achieved) << r.reason;
  // The scenario: r1 achieved first and announced second before it failed, and r2 missed the Achieved.
  EXPECT_EQ(net->applied(), 1);
  const auto first = of_type(r, "task_achieved", "first");
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].robots, std::vector<std::string>{"r1"});
  bool announced = false;
  for (const auto& e : of_type(r, "auction_opened", "second")) announced = announced || (e.robots[0] == "r1" && e.t < 2.9);
  EXPECT_TRUE(announced);
  for (const auto& e : of_type(r, "task_started", "first")) EXPECT_EQ(e.robots, std::vector<std::string>{"r1"});
}

}  // namespace
