#include <demir/control/robot_model.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demir::control {

std::vector<std::string> RobotModel::keys() {
  return {"wheel_radius", "axle", "max_wheel_speed", "robot_mass", "max_force", "max_lateral_force", "max_torque",
          "ir_range", "gripper_reach", "gripper_cone", "camera_fov", "camera_range"};
}

RobotModel RobotModel::from_params(const Params& p) {
  RobotModel m;
  auto positive = [&](const char* key, double fallback, const char* unit) {
    const double v = p.number(key, fallback, unit, true);  // any sign: -1 gets the same message as 0
    if (v <= 0.0) p.fail(key, std::string("'") + key + "' must be > 0" + (*unit ? std::string(" ") + unit : ""));
    return v;
  };
  m.wheel_radius = positive("wheel_radius", m.wheel_radius, "m");
  m.axle = positive("axle", m.axle, "m");
  m.max_wheel_speed = positive("max_wheel_speed", m.max_wheel_speed, "rad/s");
  m.mass = positive("robot_mass", m.mass, "kg");
  m.max_force = positive("max_force", m.max_force, "N");
  m.max_lateral_force = positive("max_lateral_force", m.max_lateral_force, "N");
  m.max_torque = positive("max_torque", m.max_torque, "N·m");
  m.ir_range = positive("ir_range", m.ir_range, "m");
  m.gripper_reach = p.number("gripper_reach", m.gripper_reach, "m");
  m.gripper_cone = positive("gripper_cone", m.gripper_cone, "rad");
  m.camera_fov = positive("camera_fov", m.camera_fov, "rad");
  if (m.camera_fov > 2.0 * M_PI) p.fail("camera_fov", "'camera_fov' must be at most 2π rad");
  m.camera_range = positive("camera_range", m.camera_range, "m");
  return m;
}

WheelSpeeds RobotModel::wheels(double linear, double angular) const {
  WheelSpeeds w{(linear - angular * axle / 2.0) / wheel_radius, (linear + angular * axle / 2.0) / wheel_radius};
  const double peak = std::max(std::abs(w.left), std::abs(w.right));
  if (peak > max_wheel_speed) {
    // Scaling both wheels keeps the turn radius, so a path stays a path at lower speed.
    const double s = max_wheel_speed / peak;
    w.left *= s;
    w.right *= s;
  }
  return w;
}

std::pair<double, double> RobotModel::body(const WheelSpeeds& w) const {
  return {wheel_radius * (w.left + w.right) / 2.0, wheel_radius * (w.right - w.left) / axle};
}

std::pair<double, double> RobotModel::achievable(const RobotCommand& cmd, double max_speed) const {
  const double lin = std::isfinite(cmd.linear) ? cmd.linear : 0.0;
  const double ang = std::isfinite(cmd.angular) ? cmd.angular : 0.0;
  auto [v, w] = body(wheels(lin, ang));
  if (std::abs(v) > max_speed && std::abs(v) > 0.0) {
    const double s = max_speed / std::abs(v);
    v *= s;
    w *= s;
  }
  return {v, w};
}

void RobotModel::check_speed(const RobotSpec& robot) const {
  const double top = top_speed();
  if (robot.max_speed <= top * (1.0 + 1e-9)) return;  // the default 0.075 is 10 × 0.0075 up to rounding
  auto text = [](double x) {
    std::ostringstream ss;
    ss << x;
    return ss.str();
  };
  throw InputError(robot.where, "robot '" + robot.id + "': max_speed " + text(robot.max_speed) +
                                    " m/s is above what this world's wheels allow, " + text(top) + " m/s (max_wheel_speed " +
                                    text(max_wheel_speed) + " rad/s × wheel_radius " + text(wheel_radius) +
                                    " m); lower max_speed or raise the world's max_wheel_speed");
}

int RobotModel::pushers_needed(double mass, double friction) const {
  const double resist = 1.2 * std::max(0.0, friction) * std::max(0.0, mass) * 9.81;
  return std::max(1, static_cast<int>(std::ceil(resist / max_force - 1e-9)));
}

bool RobotModel::can_grip(const Pose2& robot, double radius, const Vec2& item, double item_radius) const {
  const Vec2 d = item - robot.position;
  const double gap = d.norm() - radius - item_radius;
  if (gap > gripper_reach) return false;
  const double bearing = wrap_angle(std::atan2(d.y(), d.x()) - robot.heading);
  return std::abs(bearing) <= gripper_cone;
}

bool RobotModel::sees(const Pose2& robot, const Vec2& target) const {
  const Vec2 d = target - robot.position;
  const double r = d.norm();
  if (r > camera_range) return false;
  if (r == 0.0) return true;
  const double bearing = wrap_angle(std::atan2(d.y(), d.x()) - robot.heading);
  return std::abs(bearing) <= camera_fov / 2.0;
}

}  // namespace demir::control
