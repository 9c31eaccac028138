// A Status's achieved list is a window of the sender's learned order (docs/protocol.md, Status):
// keepalives carry what was learned since the last status, the whole list at least every
// failure_timeout. A receiver applies any window (an achieved task stays achieved, whatever the
// order), and keeps track only of the part that continues what it applied.
#include "negotiator_fixture.hpp"

namespace {

using namespace demir;
using namespace demir::test;

Status with_window(std::vector<std::string> achieved, std::uint32_t from) {
  Status s;
  s.achieved = std::move(achieved);
  s.achieved_from = from;
  return s;
}

int task_of(const Fixture& f, const std::string& id) { return f.agent->beliefs().task_index(id); }
bool achieved(const Fixture& f, const std::string& id) { return f.agent->beliefs().achieved(task_of(f, id)); }

TEST(AchievedWindow, ContinuingWindowsAndAGapAreAllApplied) {
  Fixture f;
  f.deliver({f.msg("r1", with_window({"a"}, 0))}, 1.0);
  EXPECT_TRUE(achieved(f, "a"));
  f.deliver({f.msg("r1", with_window({"b"}, 1))}, 2.0);  // continues: entry 1
  EXPECT_TRUE(achieved(f, "b"));
  // Entry 2 was in a status r3 missed; entry 3 comes: applied anyway, and entry 2 comes with
  // the next whole list.
  f.deliver({f.msg("r1", with_window({"d"}, 3))}, 3.0);
  EXPECT_TRUE(achieved(f, "d"));
  EXPECT_FALSE(achieved(f, "c"));
  f.deliver({f.msg("r1", with_window({"a", "b", "c", "d"}, 0))}, 4.0);
  EXPECT_TRUE(achieved(f, "c"));
  EXPECT_EQ(f.agent->beliefs().news(f.agent->beliefs().robot_index("r1")).achieved_applied, 4u);
}

std::vector<Status> statuses(const agent::Outbox& out) {
  std::vector<Status> s;
  for (const auto& m : out.messages)
    if (const auto* p = std::get_if<Status>(&m.message.body)) s.push_back(*p);
  return s;
}

TEST(AchievedWindow, KeepalivesCarryNewEntriesAndTheWholeListEveryTimeout) {
  Fixture f;  // heartbeat 1 s, failure_timeout 5 s: a keepalive after 5/3 s of silence
  auto heard_all = [&](double t) {
    for (const char* r : {"r1", "r2", "r4"}) f.deliver({f.msg(r, Status{})}, t);
  };
  f.deliver({f.msg("r1", Achieved{"a", {"r1"}}), f.msg("r1", Achieved{"b", {"r1"}})}, 0.5);
  std::vector<std::pair<std::uint32_t, std::vector<std::string>>> sent;
  for (double t = 1.0; t <= 12.0; t += 1.0) {
    heard_all(t);
    if (t == 4.0) f.deliver({f.msg("r2", Achieved{"c", {"r2"}})}, t);
    agent::Outbox out;
    f.agent->step(t, 1.0, RobotState{}, out);
    for (const auto& s : statuses(out)) sent.push_back({s.achieved_from, s.achieved});
  }
  ASSERT_GE(sent.size(), 4u);
  // The first keepalive has all it knows (a, b); the next only what is new (c), then nothing
  // new, until the whole list again after failure_timeout.
  EXPECT_EQ(sent[0], (std::pair<std::uint32_t, std::vector<std::string>>{0, {"a", "b"}}));
  bool saw_c = false, saw_whole_again = false;
  for (std::size_t i = 1; i < sent.size(); ++i) {
    if (sent[i].second == std::vector<std::string>{"c"}) saw_c = sent[i].first == 2;
    if (sent[i].first == 0 && sent[i].second.size() == 3) saw_whole_again = true;
    if (sent[i].first != 0) {
      EXPECT_LE(sent[i].second.size(), 1u) << "a keepalive repeated old entries";
    }
  }
  EXPECT_TRUE(saw_c) << "the entry learned at t = 4 was not sent alone, from position 2";
  EXPECT_TRUE(saw_whole_again) << "no whole list within the run";
}

TEST(AchievedWindow, ARobotHeardAgainGetsTheWholeList) {
  Fixture f;
  f.deliver({f.msg("r1", Achieved{"a", {"r1"}})}, 0.5);
  agent::Outbox out;
  f.agent->step(1.0, 1.0, RobotState{}, out);  // status with {a}
  // r2 falls silent past the timeout, then speaks: r3's next status carries everything again.
  for (double t = 2.0; t <= 7.0; t += 1.0) {
    f.deliver({f.msg("r1", Status{}), f.msg("r4", Status{})}, t);
    out = {};
    f.agent->step(t, 1.0, RobotState{}, out);
  }
  ASSERT_TRUE(f.agent->beliefs().news(f.agent->beliefs().robot_index("r2")).presumed_failed);
  f.deliver({f.msg("r2", Status{})}, 7.5);
  out = {};
  f.agent->step(8.0, 1.0, RobotState{}, out);
  const auto s = statuses(out);
  ASSERT_FALSE(s.empty()) << "no status after hearing a robot presumed failed";
  EXPECT_EQ(s.back().achieved_from, 0u);
  EXPECT_EQ(s.back().achieved, std::vector<std::string>{"a"});
}

}  // namespace
