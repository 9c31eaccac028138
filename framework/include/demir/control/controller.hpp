#pragma once
// Controllers turn what a robot senses (RobotState) into what it asks of its body (RobotCommand),
// one tick at a time. They know no engine, so the same behaviour runs on Box2D, ODE, a
// kinematic world or a real robot.
#include <demir/interfaces/world_model.hpp>

namespace demir::control {

class DEMIR_API Controller {
 public:
  virtual ~Controller();
  Controller() = default;
  Controller(const Controller&) = default;
  Controller& operator=(const Controller&) = default;

  // The command for this tick, given the robot's state after the last step.
  virtual RobotCommand step(const RobotState& state) = 0;
  // Whether the behaviour has reached its goal (its commands are then zero).
  [[nodiscard]] virtual bool done() const = 0;
};

}  // namespace demir::control
