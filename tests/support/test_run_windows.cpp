// The checker's windows for a run (check::run_windows) against what the agents' rules allow, on
// logs shaped like the campaign runs that showed where a window was too narrow.
#include "support/invariants.hpp"

#include <demir/check/run_windows.hpp>
#include <demir/config/run_config.hpp>

#include <gtest/gtest.h>

#include <sstream>

namespace {

using demir::test::check_invariants;

// Three robots that can all do t1 (3 robots, 2.6 s) on zmq_radio with the given knobs.
demir::RunConfig config(const std::string& radio) {
  demir::RunConfig c;
  demir::Task t;
  t.id = "t1";
  t.type = "work";
  demir::Slot s;
  s.count = 3;
  t.slots = {s};
  c.mission.add(t);
  c.mission.index();
  for (const char* id : {"r1", "r2", "r3"}) {
    demir::RobotSpec r;
    r.id = id;
    c.team.robots.push_back(r);
  }
  c.transport.id = "zmq_radio";
  c.transport.params = demir::Params(demir::load_yaml_string(radio, "radio"), "radio");
  c.time_step = 0.1;
  return c;
}

// Campaign seed 9, run1842 (8 % loss): r2 says its share is done at 4.6 s and fails at 4.8 s; r3's
// done was lost and its repeat came at 5.5 s, when the leader r1 reports t1 achieved naming r2.
// That is the rule (every member said it was done), not a failed robot credited.
constexpr const char* kDoneThenFailed = R"({"t":1.4,"type":"task_started","task":"t1","robots":["r1","r2","r3"]}
{"t":4.8,"type":"robot_failed","robots":["r2"]}
{"t":5.5,"type":"task_achieved","task":"t1","robots":["r1","r2","r3"]}
{"t":5.5,"type":"mission_end","achieved":true,"reason":"achieved"}
)";

std::vector<demir::test::Violation> check(const demir::RunConfig& c, const std::string& log) {
  std::istringstream in(log);
  return check_invariants(in, c.mission, c.team, demir::check::run_windows(c));
}

TEST(RunWindows, OverALossyRadioAMemberThatSaidItWasDoneMayBeCreditedWhileTheOthersRepeatTheirs) {
  const auto c = config("{loss: 0.08, latency: 0.22, jitter: 0.04}");
  const auto v = check(c, kDoneThenFailed);
  EXPECT_TRUE(v.empty()) << demir::test::format_violations(v);
  // Not for ever: past the detection window the leader would have presumed it failed.
  const auto o = demir::check::run_windows(c);
  std::ostringstream late;
  late << R"({"t":1.4,"type":"task_started","task":"t1","robots":["r1","r2","r3"]}
{"t":4.8,"type":"robot_failed","robots":["r2"]}
{"t":)" << 4.8 + o.detection_window - 0.1 << R"(,"type":"task_achieved","task":"t1","robots":["r1","r2","r3"]}
)";
  EXPECT_TRUE(check(c, late.str()).empty()) << demir::test::format_violations(check(c, late.str()));
}

TEST(RunWindows, OverARadioThatLosesNothingOnlyTheDelayIsGraced) {
  // No confirmation is ever repeated: the failed member's was the last to arrive, within the delay.
  const auto c = config("{loss: 0, latency: 0.22, jitter: 0.04}");
  const auto v = check(c, kDoneThenFailed);
  ASSERT_EQ(v.size(), 2u) << demir::test::format_violations(v);
  EXPECT_EQ(v[0].invariant, "credited");
  EXPECT_EQ(v[1].invariant, "short");
}

}  // namespace
