// Beliefs index robots by their position in the team. Agents of one process share one index
// (AgentSetup::team_index); one that is not exactly the team's must not be trusted.
#include <demir/agent/beliefs.hpp>

#include <gtest/gtest.h>

namespace {

using namespace demir;

struct NoCosts final : selection::CostOracle {
  [[nodiscard]] double cost(int) const override { return 1.0; }
  [[nodiscard]] double join_cost(int) const override { return 1.0; }
};

Team team_of(const std::vector<std::string>& ids) {
  Team t;
  for (const auto& id : ids) {
    RobotSpec r;
    r.id = id;
    t.robots.push_back(r);
  }
  return t;
}

std::shared_ptr<const IdIndex> index_of(const std::vector<std::string>& ids) {
  auto i = std::make_shared<IdIndex>();
  for (const auto& id : ids) i->add(id);
  return i;
}

TEST(Beliefs, SharedTeamIndexIsUsedOnlyWhenItIsTheTeams) {
  const Mission mission;
  const NoCosts costs;
  const auto team = team_of({"r2", "r10", "r1"});
  const agent::Beliefs own(mission, team, "r1", costs);
  const agent::Beliefs shared(mission, team, "r1", costs, index_of({"r2", "r10", "r1"}));
  // Another order, another size, other ids: each would misplace robots if it were used.
  const agent::Beliefs reordered(mission, team, "r1", costs, index_of({"r1", "r2", "r10"}));
  const agent::Beliefs shorter(mission, team, "r1", costs, index_of({"r2", "r10"}));
  const agent::Beliefs other(mission, team, "r1", costs, index_of({"x", "y", "z"}));
  for (const auto* b : {&own, &shared, &reordered, &shorter, &other}) {
    EXPECT_EQ(b->robot_index("r2"), 0);
    EXPECT_EQ(b->robot_index("r10"), 1);
    EXPECT_EQ(b->robot_index("r1"), 2);
    EXPECT_EQ(b->robot_index("x"), -1);
    EXPECT_EQ(b->snapshot().self, 2);
  }
}

// BeliefSnapshot::alive_version changes exactly when an alive flag does, so a policy that
// trusts it sees every failure and revival (and compares nothing when none happened).
TEST(Beliefs, AliveVersionChangesWithEveryAliveFlag) {
  const Mission mission;
  const NoCosts costs;
  const auto team = team_of({"r1", "r2", "r3"});
  agent::Beliefs b(mission, team, "r1", costs);
  const auto v0 = b.snapshot().alive_version;
  EXPECT_NE(v0, 0u) << "kept by the beliefs";
  b.mark_alive(1);  // already alive: no change
  EXPECT_EQ(b.snapshot().alive_version, v0);
  b.mark_failed(1);
  EXPECT_FALSE(b.alive(1));
  const auto v1 = b.snapshot().alive_version;
  EXPECT_NE(v1, v0);
  b.mark_failed(1);  // already presumed failed
  EXPECT_EQ(b.snapshot().alive_version, v1);
  b.mark_alive(1);
  EXPECT_TRUE(b.alive(1));
  EXPECT_NE(b.snapshot().alive_version, v1);
  EXPECT_NE(b.snapshot().alive_version, v0);
}

}  // namespace
