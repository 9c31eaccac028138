#pragma once
// Small builders for selection tests: missions written inline, a table of costs per task.
#include <demir/mission/mission.hpp>
#include <demir/selection/belief_snapshot.hpp>

#include <limits>
#include <string>
#include <vector>

namespace demir::selection::testing {

inline constexpr double inf = std::numeric_limits<double>::infinity();

struct TableCosts final : CostOracle {
  std::vector<double> costs, joins;
  double cost(int t) const override { return costs.at(static_cast<std::size_t>(t)); }
  double join_cost(int t) const override { return joins.empty() ? costs.at(static_cast<std::size_t>(t)) : joins.at(static_cast<std::size_t>(t)); }
};

inline Task task(std::string id, std::vector<Slot> slots, std::vector<std::string> deps = {}, double reqcs = 0) {
  Task t;
  t.id = std::move(id);
  t.type = "work";
  t.slots = std::move(slots);
  t.deps = std::move(deps);
  t.reqcs = reqcs;
  return t;
}

inline Slot slot(std::vector<std::string> caps, int count = 1) {
  Slot s;
  s.capabilities = std::move(caps);
  s.count = count;
  return s;
}

inline RobotBelief robot(std::string id, std::vector<std::string> caps) {
  RobotBelief r;
  r.id = std::move(id);
  r.capabilities = std::move(caps);
  return r;
}

inline BeliefSnapshot snapshot(const Mission& m, std::vector<RobotBelief> robots, int self, const CostOracle& costs) {
  BeliefSnapshot s;
  s.mission = &m;
  s.tasks.resize(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) s.tasks[i].reqno = m.tasks()[i].reqno();
  s.robots = std::move(robots);
  s.self = self;
  s.costs = &costs;
  return s;
}

}  // namespace demir::selection::testing
