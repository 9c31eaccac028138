#include "support/world_context.hpp"

#include <algorithm>

namespace demir::test {

WorldContext::WorldContext(WorldModel& world, const Scenario& scenario, const Task& task, const RobotSpec& robot,
                           std::vector<std::string> coalition, double dt, bool spatial)
    : world_(world), scenario_(scenario), task_(task), robot_(robot), coalition_(std::move(coalition)), dt_(dt),
      spatial_(spatial) {
  std::sort(coalition_.begin(), coalition_.end());
  refresh();
}

void WorldContext::refresh() { state_ = world_.robot(robot_.id); }

}  // namespace demir::test
