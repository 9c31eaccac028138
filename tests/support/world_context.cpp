#include "support/world_context.hpp"

#include <stdexcept>

namespace demir::test {

WorldContext::WorldContext(WorldModel& world, const Scenario& scenario, const Task& task, const RobotSpec& robot,
                           std::vector<std::string> coalition, double dt, bool spatial)
    : WorldExecutionContext(world, scenario, task, robot, std::move(coalition), dt) {
  if (spatial != world.features().spatial)
    throw std::invalid_argument("WorldContext: the test expects a world with" + std::string(spatial ? "" : "out") +
                                " space");
}

}  // namespace demir::test
