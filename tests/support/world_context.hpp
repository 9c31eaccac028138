#pragma once
// The shared WorldExecutionContext over a world's ground truth, constructed as these tests
// always have, with the `spatial` they expect checked against the world's features (so a test
// cannot silently run on another kind of world). `#include "support/world_context.hpp"`.
#include <demir/execution/world_execution_context.hpp>

#include <string>
#include <vector>

namespace demir::test {

class WorldContext final : public WorldExecutionContext {
 public:
  WorldContext(WorldModel& world, const Scenario& scenario, const Task& task, const RobotSpec& robot,
               std::vector<std::string> coalition, double dt, bool spatial);
};

}  // namespace demir::test
