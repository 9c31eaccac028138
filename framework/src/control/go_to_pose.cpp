#include <demir/control/go_to_pose.hpp>

#include <algorithm>
#include <cmath>

namespace demir::control {

GoToPose::GoToPose(Vec2 goal, std::optional<double> heading, GoToPoseOptions options)
    : goal_(std::move(goal)), heading_(heading), opt_(options) {}

void GoToPose::retarget(Vec2 goal, std::optional<double> heading) {
  goal_ = std::move(goal);
  heading_ = heading;
  done_ = false;
}

RobotCommand GoToPose::step(const RobotState& s) {
  RobotCommand cmd;
  if (done_ || !s.alive) return cmd;
  const Vec2 d = goal_ - s.pose.position;
  const double dist = d.norm();
  if (dist > opt_.tolerance) {
    const double err = wrap_angle(std::atan2(d.y(), d.x()) - s.pose.heading);
    cmd.angular = std::clamp(opt_.heading_gain * err, -opt_.max_turn, opt_.max_turn);
    // Turn first when the goal is behind; slow down near it so as not to overshoot.
    cmd.linear = opt_.max_speed * std::max(0.0, std::cos(err)) * std::min(1.0, dist / opt_.slow_radius);
    if (opt_.avoid && dist > opt_.avoid_off_radius) {
      const std::size_t n = std::min(s.proximity.size(), s.proximity_angles.size());
      double turn = 0.0, slow = 1.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double a = wrap_angle(s.proximity_angles[i]);
        if (std::abs(a) >= M_PI / 2 + 1e-6 || s.proximity[i] >= opt_.avoid_range) continue;
        const double closeness = 1.0 - std::max(0.0, s.proximity[i]) / opt_.avoid_range;
        // Steer away from the side that sees something; dead ahead, turn left.
        turn += (a > 1e-9 ? -1.0 : 1.0) * closeness * std::cos(a);
        if (std::abs(a) < M_PI / 3) slow = std::min(slow, 1.0 - closeness);
      }
      cmd.angular = std::clamp(cmd.angular + opt_.avoid_gain * turn, -opt_.max_turn, opt_.max_turn);
      cmd.linear *= std::max(0.0, slow);
    }
    return cmd;
  }
  if (heading_) {
    const double err = wrap_angle(*heading_ - s.pose.heading);
    if (std::abs(err) > opt_.heading_tolerance) {
      cmd.angular = std::clamp(opt_.heading_gain * err, -opt_.max_turn, opt_.max_turn);
      return cmd;
    }
  }
  done_ = true;
  return cmd;
}

}  // namespace demir::control
