#include <demir/selection/belief_snapshot.hpp>
#include <demir/selection/dptss_selector.hpp>

#include <cmath>
#include <string>

namespace demir::selection {

CostOracle::~CostOracle() = default;

BeliefSnapshot BeliefSnapshot::initial(const Mission& mission, const Team& team, int self, const CostOracle& costs) {
  BeliefSnapshot s;
  s.mission = &mission;
  s.tasks.resize(mission.size());
  for (std::size_t i = 0; i < mission.size(); ++i) s.tasks[i].reqno = mission.tasks()[i].reqno();
  for (const auto& r : team.robots) s.robots.push_back({r.id, r.capabilities, true, -1});
  s.self = self;
  if (self >= 0 && static_cast<std::size_t>(self) < team.robots.size())
    s.curcs = team.robots[static_cast<std::size_t>(self)].capacity;
  s.costs = &costs;
  return s;
}

void BeliefSnapshot::validate() const {
  const auto fail = [](const std::string& m) { throw InputError("belief snapshot: " + m); };
  if (mission == nullptr) fail("no mission");
  if (costs == nullptr) fail("no cost oracle");
  if (tasks.size() != mission->size())
    fail(std::to_string(tasks.size()) + " task beliefs for a mission of " + std::to_string(mission->size()) + " tasks");
  if (self < 0 || static_cast<std::size_t>(self) >= robots.size())
    fail("self index " + std::to_string(self) + " outside the " + std::to_string(robots.size()) + " known robots");
  if (std::isnan(curcs) || curcs < 0) fail("curcs must be >= 0");
  if (!std::isfinite(now)) fail("now must be finite");
  const int n = static_cast<int>(tasks.size()), m = static_cast<int>(robots.size());
  for (int i = 0; i < n; ++i) {
    const auto& t = tasks[static_cast<std::size_t>(i)];
    const std::string& id = mission->tasks()[static_cast<std::size_t>(i)].id;
    if (t.reqno < 0) fail("task '" + id + "': reqno " + std::to_string(t.reqno) + " < 0");
    for (int r : t.coalition)
      if (r < 0 || r >= m) fail("task '" + id + "': coalition member " + std::to_string(r) + " is not a known robot");
  }
  for (const auto& r : robots)
    if (r.task < -1 || r.task >= n) fail("robot '" + r.id + "': current task " + std::to_string(r.task) + " out of range");
}

std::size_t memory_bytes(const BeliefSnapshot& s) {
  std::size_t b = sizeof(s) + s.tasks.capacity() * sizeof(TaskBelief) + s.robots.capacity() * sizeof(RobotBelief);
  for (const auto& t : s.tasks) b += t.coalition.capacity() * sizeof(int);
  for (const auto& r : s.robots) {
    b += r.id.capacity();
    for (const auto& c : r.capabilities) b += sizeof(c) + c.capacity();
  }
  return b;
}

}  // namespace demir::selection
