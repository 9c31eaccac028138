// A member whose leader says it is elsewhere: it left the coalition without the member hearing
// it (docs/allocation.md, Coalition repair). Campaign seed 1, run7146 (10 % loss): the member
// waited on a leader gone to another task until the time limit.
#include "negotiator_fixture.hpp"

#include <gtest/gtest.h>

namespace demir::test {
namespace {

Message status_at(Fixture& f, const std::string& from, double sent, const std::string& task,
                  std::vector<std::string> members) {
  Status s;
  if (!task.empty()) {
    s.task = task;
    s.tasks.push_back(TaskInfo{task, static_cast<int>(TaskState::in_execution), 0.0, 7.0,
                               static_cast<int>(members.size()), std::move(members)});
  }
  auto m = f.msg(from, std::move(s));
  m.time = sent;
  return m;
}

// r1 (not a member) awards a to {r2, r3}: r2, the lowest id, leads. Everyone keeps talking, so
// nobody is presumed failed; `r2_task` is what r2's statuses say it holds from t = 7 s on.
agent::Outbox member_hears_its_leader_hold(Fixture& f, const std::string& r2_task, std::vector<std::string> r2_members) {
  auto out = f.deliver({f.msg("r1", Award{"a", 10, {"r2", "r3"}, 5.0, 2})}, 0.1);
  EXPECT_EQ(replies(out).size(), 1u);
  EXPECT_TRUE(replies(out)[0].accept);
  agent::Outbox all;
  for (double t = 1; t <= 12; t += 1) {
    const bool elsewhere = t >= 7;
    auto o = f.deliver({f.msg("r1", Status{}), f.msg("r4", Status{}),
                        elsewhere ? status_at(f, "r2", t, r2_task, r2_members) : status_at(f, "r2", t, "a", {"r2", "r3"})},
                       t);
    f.agent->step(t, 0.1, RobotState{}, o);
    for (auto& e : o.events) all.events.push_back(e);
    for (auto& m : o.messages) all.messages.push_back(m);
  }
  return all;
}

TEST(LeaderLeft, AMemberWhoseLeaderLeadsAnotherCoalitionTakesOverAndRegathers) {
  Fixture f;  // r3, instant delivery
  const auto out = member_hears_its_leader_hold(f, "b", {"r1", "r2", "r4"});
  bool regathers = false;
  for (const auto& e : out.events) regathers = regathers || (e.type == "auction_opened" && e.task == "a");
  EXPECT_TRUE(regathers);
  bool keeps_self = false;
  for (const auto& [to, a] : sent<Announce>(out)) keeps_self = keeps_self || (a.task == "a" && a.members == std::vector<std::string>{"r3"});
  EXPECT_TRUE(keeps_self);
}

TEST(LeaderLeft, ALeaderOnASoloTaskMayHoldOursQueuedAndIsWaitedFor) {
  Fixture f;
  const auto out = member_hears_its_leader_hold(f, "c", {"r2"});
  for (const auto& e : out.events) EXPECT_NE(e.type, "auction_opened") << e.task;
}

}  // namespace
}  // namespace demir::test
