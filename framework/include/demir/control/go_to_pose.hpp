#pragma once
// Go to a position (and optionally a heading) while steering around what the IR sensors see.
// Avoidance blends, by how close the nearest front reading is, the goal's pull with a turn away
// from the more blocked side, and slows down as much; the side sensors (±90°) do not block, so
// the robot skirts an obstacle. It is off close to the goal, where what is in front is usually
// what we came for.
#include <demir/control/controller.hpp>

#include <optional>

namespace demir::control {

struct GoToPoseOptions {
  double max_speed{0.075};          // m/s
  double max_turn{2.0};             // rad/s
  double tolerance{0.02};           // m, position reached
  double heading_tolerance{0.05};   // rad, final heading reached
  double heading_gain{3.0};         // 1/s, angular = gain · heading error
  double slow_radius{0.1};          // m, speed falls linearly inside it
  bool avoid{true};                 // steer around IR readings
  double avoid_range{0.1};          // m, IR readings below this count (the sensor's range)
  double avoid_gain{2.0};           // rad/s, avoidance turn at zero range
  double avoid_off_radius{0.12};    // m, avoidance is off this close to the goal
};

class DEMIR_API GoToPose final : public Controller {
 public:
  explicit GoToPose(Vec2 goal, std::optional<double> heading = std::nullopt, GoToPoseOptions options = {});
  void retarget(Vec2 goal, std::optional<double> heading = std::nullopt);

  RobotCommand step(const RobotState& state) override;
  [[nodiscard]] bool done() const override { return done_; }
  [[nodiscard]] const GoToPoseOptions& options() const { return opt_; }
  GoToPoseOptions& options() { return opt_; }

 private:
  Vec2 goal_;
  std::optional<double> heading_;
  GoToPoseOptions opt_;
  bool done_{false};
};

}  // namespace demir::control
