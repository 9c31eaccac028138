#pragma once
// What a physical world keeps of a robot's last command, the same for every engine: the body
// velocity its wheels can reach, the pending grip request, and whether it still runs. A world
// plugin's robot derives from it, so command() and disable() mean the same on Box2D and ODE.
#include <demir/control/robot_model.hpp>
#include <demir/interfaces/world_model.hpp>

#include <string>
#include <tuple>

namespace demir::control {

struct RobotDrive {
  double v{0.0}, w{0.0};  // m/s, rad/s: commanded and reachable
  bool alive{true};
  RobotCommand::Grip grip{RobotCommand::Grip::none};
  std::string grip_object;

  // A failed robot ignores commands; a grip request stays until the next one.
  void apply(const RobotCommand& cmd, const RobotModel& model, double max_speed) {
    if (!alive) return;
    std::tie(v, w) = model.achievable(cmd, max_speed);
    if (cmd.grip != RobotCommand::Grip::none) {
      grip = cmd.grip;
      grip_object = cmd.grip_object;
    }
  }
  // Wheels locked: the robot stays an obstacle, braking with its traction, and lets go.
  void disable() {
    alive = false;
    v = w = 0.0;
    grip = RobotCommand::Grip::none;
  }
};

}  // namespace demir::control
