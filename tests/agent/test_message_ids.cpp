// A message's ids are resolved once per message (agent::MessageIds): the runner resolves each
// decoded message for all the agents of its process. An agent must act the same whether it is
// given the ids, given none, or given ids of another team's index (which it must not trust).
#include "negotiator_fixture.hpp"

#include <demir/agent/message_ids.hpp>

namespace {

using namespace demir;
using namespace demir::test;

Status executing_b() {
  Status s;
  s.task = "b";
  s.executing = true;
  s.tasks = {TaskInfo{"b", 1, 9.0, 7.0, 3, {"r4", "r1", "zz", "r2"}, "state"}};
  s.achieved = {"a", "nope", "c"};
  s.achieved_from = 0;
  return s;
}

TEST(MessageIds, AStatusIsResolvedToIndices) {
  Fixture f;
  const auto& b = f.agent->beliefs();
  agent::MessageIds ids;
  agent::resolve(f.msg("r2", executing_b()), b.robot_ids(), b.mission(), ids);
  EXPECT_TRUE(ids.of(b.robot_ids(), b.mission()));
  EXPECT_EQ(ids.sender, 1);
  EXPECT_EQ(ids.task, b.task_index("b"));
  EXPECT_EQ(ids.info, 0);
  EXPECT_EQ(ids.members, (std::vector<int>{0, 1, 3}));  // sorted; "zz" is not of the team
  EXPECT_EQ(ids.achieved, (std::vector<int>{b.task_index("a"), -1, b.task_index("c")}));

  // Reused: another body's task and members, nothing of the status left behind.
  agent::resolve(f.msg("stranger", Award{"c", 1, {"r3", "r1"}, 7.0, 2}), b.robot_ids(), b.mission(), ids);
  EXPECT_EQ(ids.sender, -1);
  EXPECT_EQ(ids.task, b.task_index("c"));
  EXPECT_EQ(ids.members, (std::vector<int>{0, 2}));
  EXPECT_EQ(ids.info, -1);
  EXPECT_TRUE(ids.achieved.empty());
  agent::resolve(f.msg("r1", Ready{"elsewhere", "r1"}), b.robot_ids(), b.mission(), ids);
  EXPECT_EQ(ids.sender, 0);
  EXPECT_EQ(ids.task, -1);
  EXPECT_TRUE(ids.members.empty());
}

// What an agent believes, as text, to compare agents fed differently.
std::string beliefs_of(const agent::Agent& a) {
  std::string out;
  const auto& s = a.beliefs().snapshot();
  for (std::size_t t = 0; t < s.tasks.size(); ++t) {
    out += "task " + std::to_string(t) + " state " + std::to_string(static_cast<int>(s.tasks[t].state())) +
           " reqno " + std::to_string(s.tasks[t].reqno) + " coalition";
    for (int r : s.tasks[t].coalition) out += " " + std::to_string(r);
    out += " saved " + a.beliefs().saved(static_cast<int>(t)).state + "\n";
  }
  for (std::size_t r = 0; r < s.robots.size(); ++r) {
    const auto& n = a.beliefs().news(static_cast<int>(r));
    out += "robot " + std::to_string(r) + " task " + std::to_string(s.robots[r].task) + " alive " +
           std::to_string(s.robots[r].alive) + " applied " + std::to_string(n.achieved_applied) + " heard " +
           std::to_string(n.last_heard) + "\n";
  }
  return out;
}

TEST(MessageIds, AnAgentActsTheSameWithIdsWithoutAndWithAnotherTeamsIds) {
  Fixture plain, given, foreign;
  IdIndex other;  // the same ids in another order: indices that would be wrong for this team
  for (const char* r : {"r4", "r3", "r2", "r1"}) other.add(r);
  Status window;
  window.achieved = {"d"};
  window.achieved_from = 3;
  const std::vector<Message> script = {plain.msg("r1", Announce{"d", 1, 1, 4.0, {}, 0.0}),
                                       plain.msg("r2", executing_b()),
                                       plain.msg("r1", Status{}),
                                       plain.msg("r1", Award{"d", 1, {"r1", "r4"}, 4.0, 2}),
                                       plain.msg("r1", Start{"d", {"r4", "r1"}}),
                                       plain.msg("r4", window),
                                       plain.msg("r1", Achieved{"c", {"r1"}})};
  for (std::size_t i = 0; i < script.size(); ++i) {
    const double now = 1.0 + static_cast<double>(i);
    const auto a = plain.deliver({script[i]}, now);
    std::vector<agent::MessageIds> own(1), theirs(1);
    agent::resolve(script[i], given.agent->beliefs().robot_ids(), given.agent->beliefs().mission(), own[0]);
    agent::resolve(script[i], other, foreign.agent->beliefs().mission(), theirs[0]);
    agent::Outbox b, c;
    given.agent->receive(now, agent::Inbox{{&script[i], &own[0]}}, b);
    foreign.agent->receive(now, agent::Inbox{{&script[i], &theirs[0]}}, c);
    ASSERT_EQ(a.messages.size(), b.messages.size()) << "message " << i;
    ASSERT_EQ(a.messages.size(), c.messages.size()) << "message " << i;
    for (std::size_t k = 0; k < a.messages.size(); ++k) {
      EXPECT_EQ(a.messages[k].message, b.messages[k].message);
      EXPECT_EQ(a.messages[k].message, c.messages[k].message);
    }
    EXPECT_EQ(beliefs_of(*plain.agent), beliefs_of(*given.agent)) << "after message " << i;
    EXPECT_EQ(beliefs_of(*plain.agent), beliefs_of(*foreign.agent)) << "after message " << i;
    if (i == 4) {
      const auto& d = plain.agent->beliefs().task(plain.agent->beliefs().task_index("d"));
      EXPECT_EQ(d.state(), TaskState::in_execution);
      EXPECT_EQ(d.coalition, (std::vector<int>{0, 3}));
    }
  }
  // The script did change what it believes: b in execution by r1, r2, r4 (not the stranger),
  // a and c achieved; d's entry does not continue r4's applied part, and is applied anyway.
  const auto& bl = plain.agent->beliefs();
  EXPECT_TRUE(bl.achieved(bl.task_index("a")));
  EXPECT_TRUE(bl.achieved(bl.task_index("c")));
  EXPECT_TRUE(bl.achieved(bl.task_index("d")));
  EXPECT_FALSE(plain.agent->busy());
  EXPECT_EQ(bl.task(bl.task_index("b")).coalition, (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(bl.saved(bl.task_index("b")).state, "state");
}

}  // namespace
