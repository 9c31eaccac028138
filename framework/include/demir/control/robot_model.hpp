#pragma once
// The Khepera II-like robot every physical world builds: a 70 mm differential-drive disc with
// 8 IR proximity sensors, an optional gripper and an optional camera. One struct read from a
// world plugin's YAML block, so Box2D, ODE and any other engine agree on the same robot.
#include <demir/config/params.hpp>
#include <demir/core/geometry.hpp>
#include <demir/interfaces/world_model.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace demir::control {

// Wheel speeds of a differential drive, rad/s.
struct WheelSpeeds {
  double left{0.0};
  double right{0.0};
};

struct DEMIR_API RobotModel {
  double wheel_radius{0.0075};    // m
  double axle{0.053};             // m, distance between the wheels
  double max_wheel_speed{10.0};   // rad/s (10 rad/s ≈ 0.075 m/s)
  double mass{0.08};              // kg (Khepera II: 80 g)
  double max_force{0.5};          // N, traction limit of the drive along the heading
  double max_lateral_force{1.0};  // N, how hard the wheels resist sliding sideways
  double max_torque{0.01};        // N·m, yaw torque limit of the drive
  double ir_range{0.1};           // m, from the robot's rim
  double gripper_reach{0.03};     // m, gap between rims within which an item can be gripped
  double gripper_cone{1.0472};    // rad, half-angle in front of the robot where gripping works
  double camera_fov{1.0472};      // rad, full horizontal field of view
  double camera_range{1.0};       // m, from the robot's centre

  // Khepera II sensor bearings (rad, counter-clockwise from the heading): six in front, two behind.
  // Degrees: 90, 45, 10, -10, -45, -90, -170, 170.
  static constexpr double kDeg = M_PI / 180.0;
  static constexpr std::array<double, 8> kIrBearings{90 * kDeg, 45 * kDeg, 10 * kDeg, -10 * kDeg,
                                                     -45 * kDeg, -90 * kDeg, -170 * kDeg, 170 * kDeg};

  // Reads the keys above from `params` (defaults as written); refuses bad values with their location.
  static RobotModel from_params(const Params& params);
  // The keys from_params() reads, for Params::allow().
  static std::vector<std::string> keys();

  // Wheel speeds for a body command, each clamped to max_wheel_speed while keeping the turn radius.
  [[nodiscard]] WheelSpeeds wheels(double linear, double angular) const;
  // The body velocity (linear m/s, angular rad/s) that wheel speeds produce.
  [[nodiscard]] std::pair<double, double> body(const WheelSpeeds& w) const;
  // What a command becomes on this robot: wheel-clamped, then linear capped at `max_speed` (m/s).
  [[nodiscard]] std::pair<double, double> achievable(const RobotCommand& cmd, double max_speed) const;
  // The fastest straight drive the wheels allow, m/s (max_wheel_speed × wheel_radius).
  [[nodiscard]] double top_speed() const { return max_wheel_speed * wheel_radius; }
  // Refuses, at the robot, a max_speed above top_speed(): the wheels would cap it without a word,
  // and every travel-time cost and time bound computed from max_speed would be wrong.
  void check_speed(const RobotSpec& robot) const;

  // Robots needed to push a box of `mass` (kg) and ground `friction` μ: the least n whose
  // n·max_force beats μ·m·g (g = 9.81 m/s²) by 20 %, so the box moves rather than creeps.
  // The `reqno` a push task should ask for.
  [[nodiscard]] int pushers_needed(double mass, double friction) const;

  // Whether an item at `item` (radius item_radius) can be gripped by a robot at `robot` of `radius`.
  [[nodiscard]] bool can_grip(const Pose2& robot, double radius, const Vec2& item, double item_radius) const;
  // Whether `target` is inside the camera's field of view and range from `robot`.
  [[nodiscard]] bool sees(const Pose2& robot, const Vec2& target) const;
};

}  // namespace demir::control
